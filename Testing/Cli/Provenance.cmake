# Provenance: an image written by gratin render gives its pipeline back and renders again to the
# same pixels; a moved or changed input is named; the same render in two processes is identical.
#   GRATIN, PIPELINE (an example with a mesh input), MESH (the file it names), SAVER (a
#   pipeline with a saver node), DIR (scratch)
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR}/work ${DIR}/elsewhere)

include(${CMAKE_CURRENT_LIST_DIR}/RunGratin.cmake)

function(same a b)
    run(CMD compare ${a} ${b} --threshold 0 --max-outliers 0)
endfunction()

# The pipeline and its mesh copied, so that the mesh can be changed; a --set to record.
file(COPY ${MESH} DESTINATION ${DIR}/work)
get_filename_component(mesh_name ${MESH} NAME)
file(READ ${PIPELINE} text)
string(REGEX REPLACE "mesh=\"[^\"]*\"" "mesh=\"${mesh_name}\"" text "${text}")
file(WRITE ${DIR}/work/figure.gratin "${text}")
foreach(ext png exr)
    run(CMD render work/figure.gratin --set statue.saturation=0.4 --output fig.${ext})
    # extract: the text, and a pipeline file elsewhere whose paths still reach the mesh
    run(CMD extract fig.${ext} STDERR "--set statue.saturation=0.4.*input statue:mesh '${mesh_name}' sha256 [0-9a-f]+")
    run(CMD extract fig.${ext} -o elsewhere/again-${ext}.gratin)
    run(CMD render elsewhere/again-${ext}.gratin --output again.${ext})
    same(fig.${ext} again.${ext})
    # render IMAGE: the same node, size and frame, written beside it, never over it
    run(CMD render fig.${ext})
    same(fig.${ext} fig-rerender.${ext})
    run(CMD render fig.${ext} --output fig.${ext} EXIT 2 STDERR "would overwrite the image")
endforeach()
# The --set is part of the pipeline recorded: without it the picture differs.
run(CMD render work/figure.gratin --output plain.png)
run(CMD compare fig.png plain.png --threshold 0 --max-outliers 0 EXIT 1)
# A changed input is named, with both hashes; a missing one too, and the render then fails.
file(APPEND ${DIR}/work/${mesh_name} "\n")
run(CMD render fig.png --output changed.png
    STDERR "input statue:mesh '${mesh_name}': changed since the image was made \\(sha256 [0-9a-f]+ then, [0-9a-f]+ now\\)")
file(REMOVE ${DIR}/work/${mesh_name})
run(CMD render fig.png --output gone.png EXIT 2 STDERR "input statue:mesh '${mesh_name}': missing now")
# A pipeline that writes files (a saver node) is not run from an image unless allowed.
file(COPY ${SAVER} DESTINATION ${DIR}/work)  # its saver writes beside it, not into the sources
get_filename_component(saver_name ${SAVER} NAME)
run(CMD render work/${saver_name} --output saver.png)
# What a saver writes carries its provenance too, with the saver named: rendered again without
# it (so nothing is written again, and no --allow-writes is needed), to the same pixels, at the
# frame it was written (the waves move), in PNG and EXR.
file(READ ${SAVER} saver_text)
string(REPLACE "waves-##.png" "waves-##.exr" saver_text "${saver_text}")
file(WRITE ${DIR}/work/save-exr.gratin "${saver_text}")
run(CMD render work/${saver_name} --frame 3 --output saver-3.png)
run(CMD render work/save-exr.gratin --frame 3 --output saver-3.png)
foreach(ext png exr)
    run(CMD extract work/waves-03.${ext}
        STDERR "node 'waves', port 'waves', frame 3, size 256x128.written by the saver node 'save'")
    run(CMD render work/waves-03.${ext} --output saved-again.${ext})
    same(work/waves-03.${ext} saved-again.${ext})
    # and its re-render renders again the same: one output, recorded as such
    run(CMD render saved-again.${ext} --output saved-third.${ext})
    same(work/waves-03.${ext} saved-third.${ext})
    run(CMD render work/waves-03.${ext} --frame 0 --output saved-frame-0.${ext})
    run(CMD compare work/waves-03.${ext} saved-frame-0.${ext} --threshold 0 --max-outliers 0 EXIT 1)
endforeach()
run(CMD render saver.png --output again-saver.png EXIT 2
    STDERR "writes files \\(node 'save' file waves-##.png\\): render it with --allow-writes")
# Allowed, it writes only where this command says: not into the folder the image names.
run(CMD render saver.png --output elsewhere/again-saver.png --allow-writes EXIT 2
    STDERR "node 'save': refusing to write")
run(CMD render saver.png --output elsewhere/again-saver.png --allow-writes --allow-write work)
# An image that gratin render did not write (compare's difference image) carries nothing.
run(CMD compare fig.png plain.png --diff diff.png EXIT 1)
run(CMD render diff.png EXIT 2 STDERR "diff.png carries no pipeline")
run(CMD extract diff.png EXIT 2 STDERR "diff.png carries no pipeline")
