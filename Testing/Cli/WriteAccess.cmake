# A pipeline writes only inside its folder, the --output folder and the folders --allow-write
# names: a saver's path that escapes through '..', an absolute path or a symbolic link is
# refused, naming the node and the path, and nothing is written there.
#   GRATIN, SAVER (a pipeline whose saver writes waves-##.png beside it), DIR (scratch)
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR}/work ${DIR}/outside ${DIR}/out)
file(CREATE_LINK ${DIR}/outside ${DIR}/work/link SYMBOLIC)
include(${CMAKE_CURRENT_LIST_DIR}/RunGratin.cmake)

file(READ ${SAVER} text)
function(pipeline name file)
    string(REPLACE "file=\"waves-##.png\"" "file=\"${file}\"" changed "${text}")
    file(WRITE ${DIR}/work/${name}.gratin "${changed}")
endfunction()

function(refused name file written)
    pipeline(${name} ${file})
    run(CMD render work/${name}.gratin --output out/${name}.png EXIT 2
        STDERR "node 'save': refusing to write [^\n]*${written}[^\n]*: a pipeline writes only inside")
    file(GLOB escaped ${DIR}/outside/* ${DIR}/*.png)
    if(escaped)
        message(FATAL_ERROR "${name}: written outside: ${escaped}")
    endif()
endfunction()

refused(parent "../escape-##.png" "escape-00.png")
refused(absolute "${DIR}/outside/abs-##.png" "abs-00.png")
refused(symlink "link/linked-##.png" "which is ${DIR}/outside/linked-00.png once links are followed")

# Allowed: beside the pipeline, inside the --output folder, and inside an --allow-write folder.
pipeline(beside "sub/../waves-##.png")
run(CMD render work/beside.gratin --output out/beside.png)
pipeline(next-to-output "${DIR}/out/saved-##.png")
run(CMD render work/next-to-output.gratin --output out/next.png)
run(CMD render work/symlink.gratin --output out/symlink.png --allow-write outside)
foreach(file work/waves-00.png out/saved-00.png outside/linked-00.png)
    if(NOT EXISTS ${DIR}/${file})
        message(FATAL_ERROR "${file} was not written")
    endif()
endforeach()
run(CMD render work/beside.gratin --allow-write nowhere EXIT 2 STDERR "--allow-write nowhere: no such folder")
