# Google Benchmark programs; each compares with a baseline in the same run (see
# Documentation/performance.md). Not timed in ctest: ctest only runs each once as a smoke test.
find_package(benchmark REQUIRED)

add_executable(gratin-bench-scheduling SchedulingBenchmark.cpp)
target_link_libraries(gratin-bench-scheduling PRIVATE gratin-test-support benchmark::benchmark)

add_executable(gratin-bench-pipeline PipelineBenchmark.cpp GlBenchmarkMain.cpp BenchmarkContext.cpp)
target_link_libraries(gratin-bench-pipeline PRIVATE Gratin::Engine benchmark::benchmark)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
add_executable(gratin-bench-solvers SolverBenchmark.cpp GlBenchmarkMain.cpp BenchmarkContext.cpp)
target_link_libraries(gratin-bench-solvers PRIVATE gratin-test-support benchmark::benchmark Eigen3::Eigen
                      PkgConfig::FFTW3F)

# Costs against the graph's size: nodes (chains, random DAGs; kept or transient outputs), edits.
add_executable(gratin-bench-scaling ScalingBenchmark.cpp GlBenchmarkMain.cpp BenchmarkContext.cpp)
target_link_libraries(gratin-bench-scaling PRIVATE gratin-test-support benchmark::benchmark)

add_executable(gratin-bench-meshes MeshLoadBenchmark.cpp GlBenchmarkMain.cpp BenchmarkContext.cpp)
target_link_libraries(gratin-bench-meshes PRIVATE gratin-test-support Gratin::Readers VTK::IOGeometry VTK::IOPLY
                      benchmark::benchmark)
vtk_module_autoinit(TARGETS gratin-bench-meshes MODULES VTK::IOGeometry VTK::IOPLY)

# The object node's g-buffer pass against VTK's vtkPolyDataMapper: the only target that links
# VTK's rendering modules; VTK renders through GLX, so it runs under Xvfb.
add_executable(gratin-bench-gbuffer GBufferBenchmark.cpp MeshBenchmarkSupport.cpp VtkMeshWindow.cpp VtkWindowSupport.cpp
               BenchmarkContext.cpp)
list(TRANSFORM GRATIN_VTK_RENDERING_MODULES PREPEND VTK:: OUTPUT_VARIABLE gratin_vtk_rendering)
target_link_libraries(gratin-bench-gbuffer PRIVATE gratin-test-support Gratin::Readers VTK::CommonDataModel
                      VTK::IOPLY ${gratin_vtk_rendering} benchmark::benchmark)
vtk_module_autoinit(TARGETS gratin-bench-gbuffer MODULES VTK::IOPLY ${gratin_vtk_rendering})

# Large scans (100 k to 10 M triangles, made by OpenMesh at start): Gratin against vtkPLYReader +
# vtkPolyDataMapper (GLX: Xvfb). plot_large_meshes.py runs it and draws the figure.
add_executable(gratin-bench-large-meshes LargeMeshBenchmark.cpp MeshBenchmarkSupport.cpp VtkMeshWindow.cpp
               VtkWindowSupport.cpp BenchmarkContext.cpp)
target_link_libraries(gratin-bench-large-meshes PRIVATE gratin-test-support Gratin::Readers
                      VTK::CommonDataModel VTK::IOPLY ${gratin_vtk_rendering} benchmark::benchmark)
vtk_module_autoinit(TARGETS gratin-bench-large-meshes MODULES VTK::IOPLY ${gratin_vtk_rendering})

# The volume node's composite ray marching against VTK's vtkGPUVolumeRayCastMapper (GLX: Xvfb).
add_executable(gratin-bench-volume VolumeBenchmark.cpp VtkVolumeWindow.cpp VtkWindowSupport.cpp
               BenchmarkContext.cpp)
target_link_libraries(gratin-bench-volume PRIVATE gratin-test-support Gratin::Readers Gratin::Vtk
                      ${gratin_vtk_rendering} benchmark::benchmark)
vtk_module_autoinit(TARGETS gratin-bench-volume MODULES ${gratin_vtk_rendering})

# Relief shading against gdaldem (GDAL's own code, in the same process).
add_executable(gratin-bench-terrain TerrainBenchmark.cpp GlBenchmarkMain.cpp BenchmarkContext.cpp)
target_link_libraries(gratin-bench-terrain PRIVATE gratin-test-support Gratin::Readers GDAL::GDAL
                      benchmark::benchmark)
target_compile_definitions(gratin-bench-terrain PRIVATE
    GRATIN_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/Testing/Data")

# Soak: the animated example for 10,000 frames, its memory and GL objects at the start and end.
add_executable(gratin-bench-soak SoakBenchmark.cpp GlBenchmarkMain.cpp BenchmarkContext.cpp)
target_link_libraries(gratin-bench-soak PRIVATE gratin-test-support benchmark::benchmark)
target_compile_definitions(gratin-bench-soak PRIVATE
    GRATIN_FLAME="${CMAKE_SOURCE_DIR}/Examples/pipelines/flame.gratin")

# Batch rendering over processes (mpirun ranks) against llvmpipe's own threads.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
    add_executable(gratin-bench-batch BatchBenchmark.cpp)
    target_link_libraries(gratin-bench-batch PRIVATE benchmark::benchmark)
    target_compile_definitions(gratin-bench-batch PRIVATE
        GRATIN_EXECUTABLE="$<TARGET_FILE:gratin>" GRATIN_MPIEXEC="${MPIEXEC_EXECUTABLE}"
        GRATIN_FLAME="${CMAKE_SOURCE_DIR}/Examples/pipelines/flame.gratin")
    add_dependencies(gratin-bench-batch gratin)
endif()

# gratin_benchmark_smoke(NAME LABELS COMMAND...): one run through RunSmoke.cmake, which fails on
# an error reported by a benchmark or on a run of no benchmark at all.
function(gratin_benchmark_smoke name labels)
    list(JOIN ARGN "@@" cmd)
    add_test(NAME benchmark.${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}"
                                            -P ${CMAKE_CURRENT_SOURCE_DIR}/RunSmoke.cmake)
    set_tests_properties(benchmark.${name} PROPERTIES LABELS "${labels}" TIMEOUT 300)
endfunction()

gratin_benchmark_smoke(solvers.smoke benchmark
    $<TARGET_FILE:gratin-bench-solvers> --benchmark_min_time=0 --benchmark_filter=/64)
gratin_benchmark_smoke(scheduling.smoke benchmark
    $<TARGET_FILE:gratin-bench-scheduling> --benchmark_min_time=0.01)
gratin_benchmark_smoke(terrain.smoke benchmark
    $<TARGET_FILE:gratin-bench-terrain> --benchmark_min_time=0 --benchmark_filter=/0/)
if(TARGET gratin-bench-batch)
    gratin_benchmark_smoke(batch.smoke "benchmark;gl"
        $<TARGET_FILE:gratin-bench-batch> --frames=2 --size=32x48)
endif()
gratin_benchmark_smoke(soak.smoke benchmark
    $<TARGET_FILE:gratin-bench-soak> --benchmark_filter=/100/)
gratin_benchmark_smoke(scaling.smoke benchmark
    $<TARGET_FILE:gratin-bench-scaling> --benchmark_filter=/10/256/256|/10$)
gratin_benchmark_smoke(pipeline.smoke benchmark
    $<TARGET_FILE:gratin-bench-pipeline> --benchmark_min_time=0 --benchmark_filter=/64/)
# The smoke check can fail: a filter that matches nothing is a failure, not a pass.
gratin_benchmark_smoke(smoke-fails-when-nothing-runs benchmark
    $<TARGET_FILE:gratin-bench-scheduling> --benchmark_min_time=0 --benchmark_filter=^NoSuchBenchmark$)
set_tests_properties(benchmark.smoke-fails-when-nothing-runs PROPERTIES WILL_FAIL TRUE)

add_executable(gratin-bench-workbench WorkbenchBenchmark.cpp)
target_link_libraries(gratin-bench-workbench PRIVATE gratin-workbench-ui gratin-test-support benchmark::benchmark)
gratin_benchmark_smoke(workbench.smoke "benchmark;x11"
    $<TARGET_FILE:gratin-bench-workbench> --benchmark_min_time=0 --benchmark_filter=/64/)
set_tests_properties(benchmark.workbench.smoke PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
    # The committed statue, small: once each, the counters show both drew it.
    gratin_benchmark_smoke(gbuffer.smoke "benchmark;gl"
        ${XVFB_RUN} -a -s "-screen 0 640x480x24 -noreset" $<TARGET_FILE:gratin-bench-gbuffer>
        --benchmark_min_time=0 --mesh=${CMAKE_SOURCE_DIR}/Testing/Data/Angel_decimated.vtp
        --size=128x128)
    # A benchmark that reports an error (here: a mesh file cut after its header, which the
    # benchmarks turn into SkipWithError) fails the smoke test, though the program exits 0.
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/cut.ply "ply\nformat ascii 1.0\nelement vertex 3\n")
    gratin_benchmark_smoke(smoke-fails-on-a-benchmark-error "benchmark;gl"
        ${XVFB_RUN} -a -s "-screen 0 640x480x24 -noreset" $<TARGET_FILE:gratin-bench-gbuffer>
        --benchmark_min_time=0 --mesh=${CMAKE_CURRENT_BINARY_DIR}/cut.ply --size=32x32)
    set_tests_properties(benchmark.smoke-fails-on-a-benchmark-error PROPERTIES WILL_FAIL TRUE)
    # The committed protein, small: both draw it, and the pictures are compared.
    gratin_benchmark_smoke(volume.smoke "benchmark;gl"
        ${XVFB_RUN} -a -s "-screen 0 640x480x24 -noreset" $<TARGET_FILE:gratin-bench-volume>
        --benchmark_min_time=0 --volume=${CMAKE_SOURCE_DIR}/Testing/Data/neghip.slc
        --preset=viridis --size=96x96)
    # The large-mesh curve, small: the plot script runs the benchmark (100 k triangles, three
    # times) and draws its figure into the build folder (python3-matplotlib).
    find_package(Python3 REQUIRED COMPONENTS Interpreter)
    gratin_benchmark_smoke(large-meshes.smoke "benchmark;gl"
        ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plot_large_meshes.py
        --bench $<TARGET_FILE:gratin-bench-large-meshes>
        -o ${CMAKE_CURRENT_BINARY_DIR}/large-meshes.png --triangles=100000 --size=128x128)
else()
    message(WARNING "xvfb-run not found: the g-buffer benchmark's smoke test is not added (install xvfb)")
endif()
