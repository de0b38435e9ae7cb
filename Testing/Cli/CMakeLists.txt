# Tests of the gratin command line: help, exit codes, errors, and image regression.
set(run ${CMAKE_COMMAND} -DWORKING_DIR=${CMAKE_CURRENT_BINARY_DIR})
set(check -P ${CMAKE_CURRENT_SOURCE_DIR}/RunAndCheck.cmake)
set(gratin $<TARGET_FILE:gratin>)
set(pipelines ${CMAKE_SOURCE_DIR}/Examples/pipelines)
set(baselines ${CMAKE_SOURCE_DIR}/Testing/Data/Baseline)
set(bad ${CMAKE_SOURCE_DIR}/Testing/Data/Bad)

# gratin_cli_test(NAME EXIT CMD... [STDOUT regex] [STDERR regex])
function(gratin_cli_test name exit)
    cmake_parse_arguments(T "" "STDOUT;STDERR" "CMD" ${ARGN})
    list(JOIN T_CMD "@@" cmd)
    set(extra "")
    if(DEFINED T_STDOUT)
        list(APPEND extra "-DEXPECT_STDOUT=${T_STDOUT}")
    endif()
    if(DEFINED T_STDERR)
        list(APPEND extra "-DEXPECT_STDERR=${T_STDERR}")
    endif()
    add_test(NAME cli.${name}
             COMMAND ${run} "-DCMD=${cmd}" -DEXPECT_EXIT=${exit} ${extra} ${check})
    set_tests_properties(cli.${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()

gratin_cli_test(help 0 CMD ${gratin} --help STDOUT "usage: gratin <command>")
gratin_cli_test(help-render 0 CMD ${gratin} render --help STDOUT "usage: gratin render PIPELINE")
gratin_cli_test(help-info 0 CMD ${gratin} info --help STDOUT "usage: gratin info PIPELINE")
gratin_cli_test(help-compare 0 CMD ${gratin} compare --help STDOUT "usage: gratin compare A B")
gratin_cli_test(no-command 2 CMD ${gratin} STDERR "usage: gratin")
gratin_cli_test(unknown-command 2 CMD ${gratin} paint STDERR "unknown command 'paint'")

gratin_cli_test(info 0 CMD ${gratin} info ${pipelines}/figure6-max.gratin
    STDOUT "node 'max'  gratin.generic.image v1.*input  img2  <- img2.image")
gratin_cli_test(info-missing-file 2 CMD ${gratin} info ${bad}/does-not-exist.gratin
    STDERR "does-not-exist.gratin: no such pipeline file")
gratin_cli_test(render-a-directory 2 CMD ${gratin} render ${bad} --output dir.png
    STDERR "Bad: is a directory, not a pipeline file")
gratin_cli_test(render-a-mesh-as-a-pipeline 2
    CMD ${gratin} render ${CMAKE_SOURCE_DIR}/Testing/Data/tetrahedron.obj --output obj.png
    STDERR "tetrahedron.obj: not a Gratin pipeline: the file is not XML")
# Resource limits: outputs past the texture budget fail with the bytes asked for, naming the node.
gratin_cli_test(render-past-the-memory-budget 2
    CMD ${gratin} render ${pipelines}/pattern.gratin --size 16384x16384 --memory-budget 1G
        --output big.png
    STDERR "node 'rings': cannot allocate 4 GiB for a 16384x16384 RGBA32F texture: [^\n]* the budget is 1 GiB")
# --stats: each node's time and outputs; intermediates are released once read unless kept.
gratin_cli_test(render-stats 0
    CMD ${gratin} render ${pipelines}/deferred-shading.gratin --size 64x64 --stats
        --output stats.png
    STDERR "gbuffer +[0-9.]+ +[0-9.]+ +128 KiB\nlighting +[0-9.]+ +[0-9.]+ +64 KiB\ntextures: peak 208 KiB held at once, 192 KiB of outputs in all, 64 KiB held at the end \\(intermediates released")
gratin_cli_test(render-stats-keeping-intermediates 0
    CMD ${gratin} render ${pipelines}/deferred-shading.gratin --size 64x64 --stats
        --keep-intermediates --output stats-kept.png
    STDERR "192 KiB of outputs in all, 208 KiB held at the end\n")
# A node's output precision, set for one render: half floats halve what the lighting holds.
gratin_cli_test(render-stats-in-half-floats 0
    CMD ${gratin} render ${pipelines}/deferred-shading.gratin --size 64x64 --stats
        --set lighting:precision=rgba16f --output stats-half.exr
    STDERR "lighting +[0-9.]+ +[0-9.]+ +32 KiB\n")
gratin_cli_test(render-bad-precision 2
    CMD ${gratin} render ${pipelines}/deferred-shading.gratin --set lighting:precision=rgb8
        --output bad-precision.exr
    STDERR "node 'lighting': setting 'precision' must be one of rgba32f, rgba16f, rg32f, r32f, got 'rgb8'")
gratin_cli_test(render-bad-memory-budget 2
    CMD ${gratin} render ${pipelines}/pattern.gratin --memory-budget lots --output b.png
    STDERR "--memory-budget expects a size such as 512M or 2G, got 'lots'")
gratin_cli_test(info-unknown-type 2 CMD ${gratin} info ${bad}/unknown-type.gratin
    STDERR "unknown-type.gratin:3: <node>: node 'typo': unknown node type 'gratin.generic.imag'")
gratin_cli_test(render-malformed 2 CMD ${gratin} render ${bad}/malformed.gratin --output bad.png
    STDERR "malformed.gratin:6: malformed XML")
gratin_cli_test(render-compile-error 2 CMD ${gratin} render ${bad}/compile-error.gratin --output ce.png
    STDERR "node 'broken': fragment shader line 3: ")
gratin_cli_test(render-unknown-option 2 CMD ${gratin} render ${pipelines}/pattern.gratin --colour red
    STDERR "unknown option --colour")
gratin_cli_test(render-bad-size 2 CMD ${gratin} render ${pipelines}/pattern.gratin --size 12by4
    STDERR "--size expects WxH")
gratin_cli_test(render-set-unknown-parameter 2
    CMD ${gratin} render ${pipelines}/pattern.gratin --set rings.nothing=1 --output x.png
    STDERR "no parameter 'nothing'")
gratin_cli_test(render-set-wrong-type 2
    CMD ${gratin} render ${pipelines}/pattern.gratin --set rings.frequency=high --output x.png
    STDERR "node 'rings': parameter 'frequency' of type float expects 1 number")
# --timeout ends a render that runs too long, naming the node; a generous one changes nothing.
gratin_cli_test(render-timeout-names-the-node 2
    CMD ${gratin} render ${bad}/endless-shader.gratin --timeout 2 --output endless.png
    STDERR "timed out after 2 s: node 'forever' was running")
gratin_cli_test(render-timeout-not-reached 0
    CMD ${gratin} render ${bad}/endless-shader.gratin --timeout 60 --size 16x16 --output ends.png)
gratin_cli_test(render-timeout-bad-value 2
    CMD ${gratin} render ${bad}/endless-shader.gratin --timeout soon
    STDERR "--timeout expects a number of seconds above 0, got 'soon'")
gratin_cli_test(render-several-sinks 2 CMD ${gratin} render ${bad}/two-sinks.gratin --output x.png
    STDERR "several final nodes \\('a', 'b'\\); choose one with --node")
add_executable(exr-layers exr-layers.cpp)
target_link_libraries(exr-layers PRIVATE Gratin::Engine)
add_test(NAME cli.render-exr-layers
         COMMAND ${CMAKE_COMMAND} -DGRATIN=${gratin} -DLAYERS=$<TARGET_FILE:exr-layers>
                 -DPIPELINE=${bad}/two-sinks.gratin -DNODE=a -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/layers.exr
                 "-DEXPECTED=^green\nred\n$" -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderExrLayers.cmake)
set_tests_properties(cli.render-exr-layers PROPERTIES LABELS "cli;gl")
gratin_cli_test(render-exr-with-port 2
    CMD ${gratin} render ${bad}/two-sinks.gratin --node a --port green --output layers.exr
    STDERR "--port chooses the output of a PNG")

gratin_cli_test(compare-identical 0 CMD ${gratin} compare ${baselines}/pattern.png ${baselines}/pattern.png
    STDOUT "RMSE 0 .*PSNR inf dB.*PASS")
gratin_cli_test(compare-different 1 CMD ${gratin} compare ${baselines}/figure6-max.png ${baselines}/blend.png
    STDOUT "max \\|A-B\\| .* at pixel \\([0-9]+, [0-9]+\\) channel .*FAIL")
gratin_cli_test(compare-size-mismatch 1 CMD ${gratin} compare ${baselines}/pattern.png ${baselines}/blend.png
    STDOUT "sizes differ: 512x512 vs 240x160")
gratin_cli_test(compare-missing-file 2 CMD ${gratin} compare ${baselines}/pattern.png ${bad}/nothing.png
    STDERR "nothing.png")
gratin_cli_test(compare-bad-threshold 2 CMD ${gratin} compare ${baselines}/pattern.png ${baselines}/pattern.png --threshold -1
    STDERR "--threshold expects a non-negative number")

# Image regression against baselines that were looked at (Testing/Data/Baseline/):
#   gratin_regression_test(NAME PIPELINE BASELINE [ARGS render-args...]
#                          [THRESHOLD rmse] [MAX_OUTLIERS n] [REASON "why this picture needs it"])
# Every test uses RMSE 0.005 per channel and 2 outlier pixels unless it gives its own tolerance,
# which must come with its REASON (Testing/README.md).
function(gratin_regression_test name pipeline baseline)
    cmake_parse_arguments(T "" "THRESHOLD;MAX_OUTLIERS;REASON" "ARGS" ${ARGN})
    if((DEFINED T_THRESHOLD OR DEFINED T_MAX_OUTLIERS) AND NOT T_REASON)
        message(FATAL_ERROR "regression.${name}: a tolerance of its own needs a REASON")
    endif()
    if(NOT DEFINED T_THRESHOLD)
        set(T_THRESHOLD 0.005)
    endif()
    if(NOT DEFINED T_MAX_OUTLIERS)
        set(T_MAX_OUTLIERS 2)
    endif()
    list(JOIN T_ARGS "%%" args)
    add_test(NAME regression.${name}
             COMMAND ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipeline}
                     -DBASELINE=${baseline} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/regression/${name}.png
                     -DTHRESHOLD=${T_THRESHOLD} -DMAX_OUTLIERS=${T_MAX_OUTLIERS} "-DARGS=${args}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderAndCompare.cmake)
    set_tests_properties(regression.${name} PROPERTIES LABELS "regression;gl")
endfunction()
gratin_regression_test(pattern ${pipelines}/pattern.gratin ${baselines}/pattern.png)
gratin_regression_test(figure6-max ${pipelines}/figure6-max.gratin ${baselines}/figure6-max.png)
gratin_regression_test(blend ${pipelines}/blend.gratin ${baselines}/blend.png)
gratin_regression_test(blend-wipe ${pipelines}/blend.gratin ${baselines}/blend-wipe.png
    ARGS --set blend.wipe=true --set blend.amount=0.4)

# Terrain: the relief map, every terrain node, Sainte Helens in 3D with tessellation, lights and
# tints side by side.
gratin_regression_test(relief-map ${pipelines}/relief-map.gratin ${baselines}/relief-map.png)
gratin_regression_test(terrain-nodes ${pipelines}/terrain-nodes.gratin ${baselines}/terrain-nodes.png)
gratin_regression_test(terrain-3d ${pipelines}/terrain-3d.gratin ${baselines}/terrain-3d.png)
gratin_regression_test(relief-variants ${pipelines}/relief-variants.gratin ${baselines}/relief-variants.png)
# GeoTIFF out: GDAL's gdalinfo finds the DEM's place and CRS on the shaded result.
find_program(GDALINFO gdalinfo REQUIRED)
set(sainte_helens_place "Size is 327, 468@@Origin = \\(557805.000000000000000,5122005.000000000000000\\)@@Pixel Size = \\(30.000000000000000,-30.000000000000000\\)@@UTM zone 10N")
function(gratin_geotiff_test name pipeline node samples expect)
    add_test(NAME cli.geotiff-${name}
             COMMAND ${CMAKE_COMMAND} -DGRATIN=${gratin} -DGDALINFO=${GDALINFO}
                     -DPIPELINE=${pipeline} -DNODE=${node} -DTIFF=${samples}
                     -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/geotiff-${name}.tif
                     "-DEXPECT=${sainte_helens_place}@@${expect}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderGeoTiff.cmake)
    set_tests_properties(cli.geotiff-${name} PROPERTIES LABELS "cli;gl")
endfunction()
gratin_geotiff_test(slope-float32 ${pipelines}/terrain-nodes.gratin slope float32
    "Band 1 Block=.*Type=Float32@@NoData Value=-9999@@STATISTICS_MAXIMUM=[4-8][0-9]\\.")
gratin_geotiff_test(relief-uint8 ${pipelines}/relief-map.gratin relief uint8
    "Type=Byte, ColorInterp=Red@@Band 4 .*ColorInterp=Alpha")
gratin_geotiff_test(hillshade-uint8-gray ${pipelines}/terrain-nodes.gratin hillshade uint8-gray
    "Band 1 Block=.*Type=Byte, ColorInterp=Gray@@NoData Value=0@@STATISTICS_MINIMUM=[1-9]")
gratin_cli_test(geotiff-bad-samples 2
    CMD ${gratin} render ${pipelines}/relief-map.gratin --output x.tif --tiff int16
    STDERR "--tiff expects float32, uint8, uint8-gray, got 'int16'")

# compare's own thresholds: the largest difference and the channels' means fail on their own.
gratin_cli_test(compare-max-fails 1
    CMD ${gratin} compare ${baselines}/blend.png ${baselines}/blend-wipe.png --threshold 1 --max 0.4
    STDOUT "channel B  RMSE 0.095[0-9]*  mean 0.063[0-9]*  max 0.498.*FAIL \\(a difference of 0.498[0-9]* > 0.4\\)")
gratin_cli_test(compare-mean-fails 1
    CMD ${gratin} compare ${baselines}/blend.png ${baselines}/blend-wipe.png --threshold 1 --mean 0.1
    STDOUT "FAIL \\(a channel's mean difference 0.129[0-9]* > 0.1\\)")
gratin_cli_test(compare-loose-limits-pass 0
    CMD ${gratin} compare ${baselines}/blend.png ${baselines}/blend-wipe.png --threshold 1 --max 0.5
        --mean 0.2 STDOUT "PASS \\(every channel's RMSE <= 1, differences <= 0.5, means <= 0.2\\)")

# Provenance: extract + render and render IMAGE give the same pixels; changed and missing inputs
# are named.
add_test(NAME cli.provenance-round-trip
         COMMAND ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipelines}/statue-curvature.gratin
                 -DMESH=${CMAKE_SOURCE_DIR}/Testing/Data/Angel_decimated.vtp
                 -DSAVER=${pipelines}/save.gratin
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/provenance -P ${CMAKE_CURRENT_SOURCE_DIR}/Provenance.cmake)
set_tests_properties(cli.provenance-round-trip PROPERTIES LABELS "cli;gl" TIMEOUT 120)
# Untrusted pipelines: saver nodes write only where the user said.
add_test(NAME cli.writes-stay-inside-the-allowed-folders
         COMMAND ${CMAKE_COMMAND} -DGRATIN=${gratin} -DSAVER=${pipelines}/save.gratin
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/write-access
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/WriteAccess.cmake)
set_tests_properties(cli.writes-stay-inside-the-allowed-folders PROPERTIES LABELS "cli;gl" TIMEOUT 120)
# Parameter sweeps and contact sheets.
add_test(NAME cli.sweep-and-sheet
         COMMAND ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipelines}/pattern.gratin
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/sweep -P ${CMAKE_CURRENT_SOURCE_DIR}/Sweep.cmake)
set_tests_properties(cli.sweep-and-sheet PROPERTIES LABELS "cli;gl" TIMEOUT 120)
# Distribution: mpirun ranks and job-array shards write what one process writes.
find_package(MPI COMPONENTS CXX)
add_test(NAME cli.distributed-renders-equal-the-single-one
         COMMAND ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipelines}/flame.gratin
                 "-DMPIEXEC=$<$<BOOL:${MPI_CXX_FOUND}>:${MPIEXEC_EXECUTABLE}>"
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/distribution
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/Distribution.cmake)
set_tests_properties(cli.distributed-renders-equal-the-single-one PROPERTIES LABELS "cli;gl"
                     TIMEOUT 180)
if(GRATIN_SANITIZE)
    # Open MPI's components are loaded with dlopen and closed by MPI_Finalize: what they leave
    # has stacks LeakSanitizer cannot name ("unknown module"), so no suppression can match it.
    # Leaks are checked in every other test; the rendering code is that of the one-process runs.
    set_tests_properties(cli.distributed-renders-equal-the-single-one PROPERTIES
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
# Determinism: the same render in two processes is bit for bit the same (EXR, 32-bit floats).
add_test(NAME cli.two-processes-render-the-same-bits
         COMMAND ${CMAKE_COMMAND} -DGRATIN=${gratin}
                 "-DPIPELINES=${pipelines}/statue-enhancement.gratin;${pipelines}/volume-dvr.gratin;${pipelines}/flame.gratin"
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/determinism -P ${CMAKE_CURRENT_SOURCE_DIR}/Determinism.cmake)
set_tests_properties(cli.two-processes-render-the-same-bits PROPERTIES LABELS "cli;gl" TIMEOUT 120)

# The regression check must be able to fail: a changed parameter or size is caught.
gratin_cli_test(regression-catches-a-change 1
    CMD ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipelines}/pattern.gratin
        -DBASELINE=${baselines}/pattern.png -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/regression/changed.png
        -DTHRESHOLD=0.005 "-DARGS=--set%%rings.frequency=13" -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderAndCompare.cmake
    STDERR "differs[ \n]+from")
# A small block far off (4x4 black pixels, every channel's RMSE still <= 0.005) is caught by the
# outlier count; a missing baseline is an error, not a difference.
gratin_cli_test(regression-catches-a-local-defect 1
    CMD ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${CMAKE_SOURCE_DIR}/Testing/Data/local-defect.gratin
        -DBASELINE=${baselines}/pattern.png -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/regression/defect.png
        -DTHRESHOLD=0.005 "-DARGS=--set%%defect.side=4" -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderAndCompare.cmake
    STDERR "16 outlier pixels > 2.*differs[ \n]+from")
gratin_cli_test(regression-without-defect-passes 0
    CMD ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${CMAKE_SOURCE_DIR}/Testing/Data/local-defect.gratin
        -DBASELINE=${baselines}/pattern.png -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/regression/no-defect.png
        -DTHRESHOLD=0.005 "-DARGS=--set%%defect.side=0" -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderAndCompare.cmake)
# A tolerance of the test's own reaches the comparison: the same 4x4 block passes when its 16
# pixels are allowed.
gratin_regression_test(local-defect-tolerated ${CMAKE_SOURCE_DIR}/Testing/Data/local-defect.gratin
    ${baselines}/pattern.png ARGS --set defect.side=4 MAX_OUTLIERS 16
    REASON "proves that a test's own tolerance is used: the 4x4 block is 16 outlier pixels")
gratin_cli_test(regression-missing-baseline-is-an-error 1
    CMD ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipelines}/pattern.gratin
        -DBASELINE=${baselines}/no-such-baseline.png -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/regression/orphan.png
        -DTHRESHOLD=0.005 -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderAndCompare.cmake
    STDERR "cannot compare")
# Several valid baselines: a wrong NAME.png and a right NAME_1.png beside it pass, and say which
# matched; with only the wrong one the test fails.
set(alternative ${CMAKE_CURRENT_BINARY_DIR}/alternative-baselines)
file(MAKE_DIRECTORY ${alternative}/two ${alternative}/one)
configure_file(${baselines}/blend.png ${alternative}/two/pattern.png COPYONLY)
configure_file(${baselines}/pattern.png ${alternative}/two/pattern_1.png COPYONLY)
configure_file(${baselines}/blend.png ${alternative}/one/pattern.png COPYONLY)
gratin_cli_test(regression-second-baseline-matches 0
    CMD ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipelines}/pattern.gratin
        -DBASELINE=${alternative}/two/pattern.png -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/regression/alternative.png
        -DTHRESHOLD=0.005 -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderAndCompare.cmake
    STDERR "matches [^\n]*pattern_1.png")
gratin_cli_test(regression-only-a-wrong-baseline-fails 1
    CMD ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipelines}/pattern.gratin
        -DBASELINE=${alternative}/one/pattern.png -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/regression/wrong.png
        -DTHRESHOLD=0.005 -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderAndCompare.cmake
    STDERR "differs[ \n]+from")
gratin_cli_test(render-size-option 1
    CMD ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipelines}/pattern.gratin
        -DBASELINE=${baselines}/pattern.png -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/regression/small.png
        -DTHRESHOLD=0.005 "-DARGS=--size%%64x32" -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderAndCompare.cmake
    STDERR "sizes differ: 64x32 vs 512x512")

# Animation: frame ranges, sequences, video, progress.
gratin_regression_test(flame-frame40 ${pipelines}/flame.gratin ${baselines}/flame-frame40.png ARGS --frame 40)
add_test(NAME cli.sequence-frame-matches-single-render
         COMMAND ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipelines}/flame.gratin
                 -DFIRST=28 -DLAST=31 -DFRAME=30 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/sequence
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/SequenceFrameMatchesSingleRender.cmake)
set_tests_properties(cli.sequence-frame-matches-single-render PROPERTIES LABELS "cli;gl")
gratin_cli_test(render-frames-progress 0
    CMD ${gratin} render ${pipelines}/flame.gratin --frames 3-5 --size 32x48 --output "progress-##.png"
    STDOUT "progress-03.png\n.*progress-04.png\n.*progress-05.png" STDERR "frame 5 \\(3/3, [0-9]+ s left\\)")
gratin_cli_test(render-frames-bad-range 2 CMD ${gratin} render ${pipelines}/flame.gratin --frames 9-2
    STDERR "--frames 9-2: the last frame is before the first")
gratin_cli_test(render-frame-and-frames 2 CMD ${gratin} render ${pipelines}/flame.gratin --frame 1 --frames 1-2
    STDERR "use --frame or --frames, not both")
gratin_cli_test(render-video-without-ffmpeg 2
    CMD ${CMAKE_COMMAND} -E env PATH=/nonexistent ${gratin} render ${pipelines}/flame.gratin --frames 0-2 --output v.mp4
    STDERR "video output needs ffmpeg")
find_program(FFPROBE ffprobe)
if(FFPROBE)
    add_test(NAME cli.render-video
             COMMAND ${CMAKE_COMMAND} -DGRATIN=${gratin} -DFFPROBE=${FFPROBE}
                     -DPIPELINE=${pipelines}/flame.gratin -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/flame.mp4
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderVideo.cmake)
    set_tests_properties(cli.render-video PROPERTIES LABELS "cli;gl")
else()
    message(WARNING "ffprobe not found: the video output test is not built (install ffmpeg)")
endif()

# Groups: a grouped example, and parameters inside groups from the command line.
gratin_regression_test(sharpen ${pipelines}/sharpen.gratin ${baselines}/sharpen.png)
gratin_cli_test(render-set-inside-group 1
    CMD ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipelines}/sharpen.gratin
        -DBASELINE=${baselines}/sharpen.png -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/regression/sharper.png
        -DTHRESHOLD=0.005 "-DARGS=--set%%sharpen/unsharp.amount=4" -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderAndCompare.cmake
    STDERR "differs[ \n]+from")
gratin_cli_test(render-set-unknown-group-node 2
    CMD ${gratin} render ${pipelines}/sharpen.gratin --set sharpen/nothing.amount=4 --output x.png
    STDERR "no node named 'sharpen/nothing'")
# Built-in plugin (Gaussian blur) and node file (sharpen) from the node library.
gratin_regression_test(blur ${pipelines}/blur.gratin ${baselines}/blur.png)
gratin_cli_test(nodes-lists-library-types 0 CMD ${gratin} nodes
    STDOUT "gratin.filter.gaussian-blur v1  Filter/Gaussian blur  \\([^)]*gratin-filters.so\\).*gratin.filter.sharpen v1")
gratin_cli_test(help-nodes 0 CMD ${gratin} nodes --help STDOUT "GRATIN_NODE_PATH")

# The installable package: installed once (a fixture), then an out-of-tree plugin and the
# numbered C++ examples are built against it with find_package(Gratin), as a user builds them.
set(package_prefix ${CMAKE_CURRENT_BINARY_DIR}/package/prefix)
add_test(NAME package.install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${package_prefix}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallPackage.cmake)
set_tests_properties(package.install PROPERTIES LABELS package FIXTURES_SETUP package)
add_test(NAME package.out-of-tree-plugin
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${package_prefix} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package/plugin -DGRATIN=${gratin}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/OutOfTreePlugin.cmake)
set_tests_properties(package.out-of-tree-plugin PROPERTIES LABELS "package;gl" TIMEOUT 300
                     FIXTURES_REQUIRED package)
# A user's own image tests (gratin_add_image_test), out of tree against the installed package.
add_test(NAME package.user-image-tests
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${package_prefix} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package/image-tests
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/UserImageTests.cmake)
set_tests_properties(package.user-image-tests PROPERTIES LABELS "package;gl" TIMEOUT 300
                     FIXTURES_REQUIRED package)
# gratin_example(cxx|python NAME BASELINE [STDOUT regex] ARGS ...): Examples/Cxx/NAME built
# against the installed package, or Examples/Python/NAME.py run against the installed module;
# its image ({output} in ARGS) compared with BASELINE.
function(gratin_example language name baseline)
    cmake_parse_arguments(T "" "STDOUT" "ARGS" ${ARGN})
    list(JOIN T_ARGS "%%" args)
    set(common "-DARGS=${args}" -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/package/${name}.png
               -DBASELINE=${baseline} -DTHRESHOLD=0.005 -DGRATIN=${gratin})
    if(T_STDOUT)
        list(APPEND common "-DSTDOUT=${T_STDOUT}")
    endif()
    if(language STREQUAL "cxx")
        set(run -DPREFIX=${package_prefix} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package/${name} -DEXAMPLE=${name}
                -P ${CMAKE_CURRENT_SOURCE_DIR}/CxxExample.cmake)
    else()
        set(run -DPYTHON=${Python3_EXECUTABLE} -DSITE=${package_prefix}/${GRATIN_PYTHON_SITE_DIR}
                -DSCRIPT=${CMAKE_SOURCE_DIR}/Examples/Python/${name}.py
                -P ${CMAKE_CURRENT_SOURCE_DIR}/PythonExample.cmake)
    endif()
    add_test(NAME example.${language}.${name} COMMAND ${CMAKE_COMMAND} ${common} ${run})
    set_tests_properties(example.${language}.${name} PROPERTIES
        LABELS "package;gl;example;${language}" TIMEOUT 300 FIXTURES_REQUIRED package)
endfunction()
set(statue ${CMAKE_SOURCE_DIR}/Testing/Data/Angel_decimated.vtp)
set(cat ${CMAKE_SOURCE_DIR}/Testing/Data/chelsea-240.png)
gratin_example(cxx 01-MeshGBufferLambert ${baselines}/cxx-01-mesh-gbuffer-lambert.png
    STDOUT "moving the light re-ran 1 node" ARGS ${statue} {output} 256)
gratin_example(cxx 02-VtkFilterInAPipeline ${baselines}/cxx-02-vtk-filter-in-a-pipeline.png
    ARGS ${cat} {output})
gratin_example(cxx 03-SceneNodeWithScalarBar ${baselines}/cxx-03-scene-node-with-scalar-bar.png
    ARGS ${pipelines}/relief-map.gratin {output})
gratin_example(cxx 04-InteractiveCamera ${baselines}/cxx-04-interactive-camera.png
    ARGS ${statue} {output} 3)
if(GRATIN_BUILD_PYTHON)
    # The Python mirrors of the C++ examples draw the same pictures: the same baselines.
    gratin_example(python 01_mesh_gbuffer_lambert ${baselines}/cxx-01-mesh-gbuffer-lambert.png
        STDOUT "moving the light re-ran 1 node" ARGS ${statue} {output} 256)
    gratin_example(python 02_vtk_numpy ${baselines}/python-02-vtk-numpy.png ARGS ${cat} {output})
    gratin_example(python 03_legend_over_relief ${baselines}/cxx-03-scene-node-with-scalar-bar.png
        ARGS ${pipelines}/relief-map.gratin {output})
    gratin_example(python 04_interactive_camera ${baselines}/cxx-04-interactive-camera.png
        ARGS ${statue} {output} 3)
endif()
gratin_regression_test(diffusion ${pipelines}/diffusion.gratin ${baselines}/diffusion.png)
gratin_regression_test(color-transfer ${pipelines}/color-transfer.gratin ${baselines}/color-transfer.png)
gratin_regression_test(fft-lowpass ${pipelines}/fft-lowpass.gratin ${baselines}/fft-lowpass.png)
add_test(NAME cli.saver-writes-frames
         COMMAND ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipelines}/save.gratin
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/saver -P ${CMAKE_CURRENT_SOURCE_DIR}/SaverWritesFrames.cmake)
set_tests_properties(cli.saver-writes-frames PROPERTIES LABELS "cli;gl")
# Generic ping-pong and pyramid kinds: the paper's Figures 10 and 9.
gratin_regression_test(figure10-anisotropic ${pipelines}/figure10-anisotropic.gratin ${baselines}/figure10-anisotropic.png)
gratin_regression_test(figure9-minmax ${pipelines}/figure9-minmax.gratin ${baselines}/figure9-minmax.png)
gratin_regression_test(figure7-quadratic ${pipelines}/figure7-quadratic.gratin ${baselines}/figure7-quadratic.png)
# Generic object node: a scanned statue read through Readers/ (VTK).
gratin_regression_test(object ${pipelines}/object.gratin ${baselines}/object.png)
# Volumes (gratin.generic.volume) through the transfer function: composite, projection,
# isosurface shaded deferred, slices, a mesh composited through its depth, a velocity field.
# The biology example: a molecular surface coloured by the charge its PLY file carries per vertex,
# with the library's screen-space occlusion and outlines.
gratin_regression_test(molecule-charge ${pipelines}/molecule-charge.gratin ${baselines}/molecule-charge.png)
# The scanned statue coloured by the mean curvature the object node computes (OpenMesh).
gratin_regression_test(statue-curvature ${pipelines}/statue-curvature.gratin ${baselines}/statue-curvature.png)
# The archeology example: Lambert, radiance scaling and exaggerated shading side by side.
gratin_regression_test(statue-enhancement ${pipelines}/statue-enhancement.gratin ${baselines}/statue-enhancement.png)
# The lit-sphere variant: a MatCap painted in GLSL, and radiance scaling of it.
gratin_regression_test(statue-matcap ${pipelines}/statue-matcap.gratin ${baselines}/statue-matcap.png)
foreach(example volume-dvr volume-mip volume-isosurface volume-slices volume-mesh-composite
                volume-vectors)
    gratin_regression_test(${example} ${pipelines}/${example}.gratin ${baselines}/${example}.png)
endforeach()
# --set on a keyframed parameter replaces its keyframes (the render changes).
gratin_cli_test(render-set-animated-parameter 1
    CMD ${CMAKE_COMMAND} -DGRATIN=${gratin} -DPIPELINE=${pipelines}/flame.gratin
        -DBASELINE=${baselines}/flame-frame40.png -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/regression/flame-dark.png
        -DTHRESHOLD=0.005 "-DARGS=--frame%%40%%--set%%flame.intensity=0.2" -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderAndCompare.cmake
    STDERR "replaces its keyframes.*differs[ \n]+from")
gratin_regression_test(figure8-histogram ${pipelines}/figure8-histogram.gratin ${baselines}/figure8-histogram.png)
gratin_regression_test(deferred-shading ${pipelines}/deferred-shading.gratin ${baselines}/deferred-shading.png)
gratin_regression_test(figure1-curvature ${pipelines}/figure1-curvature.gratin ${baselines}/figure1-curvature.png)
gratin_regression_test(figure1-color-transfer ${pipelines}/figure1-color-transfer.gratin ${baselines}/figure1-color-transfer.png)

# Declared settings from the command line: listed by info, changed by --set NODE:SETTING=VALUE,
# checked against their declaration.
gratin_cli_test(info-settings 0 CMD ${gratin} info ${pipelines}/object.gratin
    STDOUT "setting mesh : file \\(mesh: \\.obj, \\.ply")
gratin_cli_test(render-set-setting-bad-value 2
    CMD ${gratin} render ${pipelines}/figure10-anisotropic.gratin --set "anisotropic:passes=0"
        --output bad.png
    STDERR "setting 'passes' must be an integer from 1 to 10000, got '0'")
gratin_cli_test(render-set-unknown-setting 2
    CMD ${gratin} render ${pipelines}/figure6-max.gratin --set "img1:mesh=x.ply" --output bad.png
    STDERR "node 'img1': no setting 'mesh' \\(settings: file\\)")

# The node catalogue: JSON for tools, and Documentation/nodes.md generated from it.
gratin_cli_test(nodes-json 0 CMD ${gratin} nodes --json
    STDOUT "\"id\": \"gratin.generic.object\".*\"settings\": \\[{\"name\": \"mesh\", \"type\": \"file\"")
set(catalogue -DGRATIN=$<TARGET_FILE:gratin> -DPAGE=${CMAKE_SOURCE_DIR}/Documentation/nodes.md
              -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/nodes-catalogue
              -P ${CMAKE_CURRENT_SOURCE_DIR}/NodesCatalogue.cmake)
add_test(NAME docs.nodes-catalogue COMMAND ${CMAKE_COMMAND} ${catalogue})
set_tests_properties(docs.nodes-catalogue PROPERTIES LABELS cli)
add_custom_target(nodes-doc COMMAND ${CMAKE_COMMAND} -DUPDATE=ON ${catalogue}
                  DEPENDS gratin gratin-filters COMMENT "Regenerating Documentation/nodes.md")
# The statue example pointed at another mesh without editing its file.
gratin_cli_test(render-set-mesh 0
    CMD ${gratin} render ${pipelines}/object.gratin
        --set "angel:mesh=${CMAKE_SOURCE_DIR}/Testing/Data/tetrahedron.obj" --output tetra.png
    STDOUT "tetra.png")
gratin_cli_test(render-set-missing-mesh 2
    CMD ${gratin} render ${pipelines}/object.gratin --set "angel:mesh=no-such-mesh.ply"
        --output none.png
    STDERR "node .angel.: .*no-such-mesh.ply: cannot open the mesh file")
