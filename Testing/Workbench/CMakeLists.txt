# Qt Test suite of the workbench: real widgets on a real display (Xvfb under ctest, started by
# ./setup.sh test). Each function is its own ctest entry, so a failure names the step.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(gratin-workbench-tests WorkbenchTest.cpp)
set_target_properties(gratin-workbench-tests PROPERTIES AUTOMOC ON)
target_link_libraries(gratin-workbench-tests PRIVATE gratin-workbench-ui Gratin::Readers Qt6::Test)
target_compile_definitions(gratin-workbench-tests PRIVATE
    GRATIN_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/Examples"
    GRATIN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GRATIN_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/Testing/Plugins")
add_dependencies(gratin-workbench-tests gratin-filters FilePlugin)

set(workbench_test_home ${CMAKE_CURRENT_BINARY_DIR}/home)
foreach(test_function
        addNodesFromTheLibraryAndConnectByDragging
        buildFigure6FromScratchCompareProbeSaveAndReopen
        parameterChangeUpdatesTheViewerAndUndoRestoresIt
        fastSliderEditsEndOnTheEnginesRenderOfTheLastValue
        droppedIntermediatesFreeTheirMemoryAndTheViewAndThumbnailsStay
        aPipelineClosedWhileItEvaluatesStopsBetweenTwoNodes
        savedPipelineReopensIdentical
        compileErrorIsMarkedOnTheRightLineAndTheLastProgramStays
        probeShowsTheExactTexelAndTheViewerDrawsItsToneMappedValue
        comparisonViewsShareViewAndProbeAndWipeBetweenTwoOutputs
        copyPasteGroupUngroupAndUndo
        timingsArriveForEveryNode
        keyframeToggleAnimatesAParameter
        closingAsksBeforeLosingChanges
        anExampleOpensAsATemplateAndSaveNeverOverwritesIt
        autosaveIsOfferedForRecoveryAfterACrash
        anEditSurvivesAKill9
        codeIsAutosavedBeforeItRuns
        aSaverOutsideThePipelinesFolderIsAskedAbout
        aNodePastTheEvaluationLimitIsReportedAndNamedForRecovery
        reloadUndoAndTimelineKeepWorkTimeAndSavedState
        aRecoveryThatFailsKeepsTheAutosave
        probeReadsTheShownTexelOfAMipLevel
        aBadFileIsReportedAndTheOpenPipelineKept
        libraryIsSearchableAndQuickAddAddsByName
        genericNodeDialogCreatesTheNodeItDescribes
        genericSettingsAreEditedUndoablyAndBadPortNamesRefused
        aNodeExportedAsANodeTypeIsInTheLibraryAfterReload
        genericNodeSpecMakesANodeAndNamesWhatIsWrong
        aPluginNodeWithAFileGetsAPickerAndItsPathFollowsSaveAs
        undoWithTheStatueInThePipelineReadsNoFile
        frameAllFramesTheMeshAndAnotherMeshIsFramedAnew
        variantsOfAParameterFillTheComparisonInOneUndoStep
        aVolumeIsOrbitedAndFramedLikeAMesh
        aTransferFunctionIsEditedOnItsCurveUndoably
        aRefusedSettingIsReportedAndTheFieldShowsTheNodesValue
        aTerrainNodeShowsItsGeoreferencingAndFollowsANewFile
        theViewerOpensOnThePipelinesResult
        aNodeIsRenamedFromItsNameFieldUndoably
        droppingAMeshMakesAShadedObjectInOneUndoStep
        openingADataFileOffersItsNodesAndAnythingElseExplainsItself
        theLayoutGivesRoomToTheCodeTheGraphAndTheProbe
        compareOpensOnTwoDifferentOutputs
        theViewersStateIsKeptPerPipeline
        warningsAreShownOnceInTheirOwnColour
        aNodeIsRenamedByDoubleClickingItsTitle
        aStrangersFirstSessionFromAMeshToASavedComparison)
    add_test(NAME workbench.${test_function} COMMAND gratin-workbench-tests ${test_function})
    # Each test its own home: autosaves and settings never mix between parallel tests.
    set_tests_properties(workbench.${test_function} PROPERTIES
        LABELS "workbench;x11" TIMEOUT 120
        ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_DATA_HOME=${workbench_test_home}/${test_function}/data;XDG_CONFIG_HOME=${workbench_test_home}/${test_function}/config")
endforeach()
