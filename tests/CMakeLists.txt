find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per library stage (tests/<stage>/*_test.cpp), so a stage's tests build and
# run against that stage alone.
function(zome_stage_tests stage)
  file(GLOB _src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*_test.cpp")
  if(NOT _src)
    return()
  endif()
  add_executable(test_${stage} ${_src})
  target_link_libraries(test_${stage} PRIVATE libzome GTest::gtest GTest::gtest_main ${ARGN})
  target_compile_definitions(test_${stage} PRIVATE
    ZOME_MESHES="${ZOME_MESHES}"
    ZOME_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    ZOME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ZOME_CLI="$<TARGET_FILE:zome>")
  target_include_directories(test_${stage} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_${stage} zome)
  gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${stage})
endfunction()

# A test binary that draws (GL) or shows a window: CTest runs it under `xvfb-run -a` on a virtual
# screen of `screen` (WxH) when xvfb-run is installed, else as it is (its display tests then skip).
find_program(ZOME_XVFB_RUN xvfb-run)
function(zome_display_test name target screen)
  if(ZOME_XVFB_RUN)
    add_test(NAME ${name} COMMAND "${ZOME_XVFB_RUN}" -a -s "-screen 0 ${screen}x24" $<TARGET_FILE:${target}>)
  else()
    add_test(NAME ${name} COMMAND ${target})
  endif()
  set_tests_properties(${name} PROPERTIES LABELS studio TIMEOUT 300)
endfunction()

zome_stage_tests(core)
zome_stage_tests(mesh)
zome_stage_tests(io)
zome_stage_tests(engine)
zome_stage_tests(cli)

# The Rationalize plugin's debugger and inspector widgets, headless (QT_QPA_PLATFORM=offscreen
# is set by the tests themselves), fed traces recorded by zome::TraceRecorder.
if(TARGET zome_rationalize_widgets)
  zome_stage_tests(rationalize_widgets zome_rationalize_widgets)
endif()

# Zome Studio (needs Qt; the host and its plugins are built when Qt5 is found).
if(TARGET zome-studio AND TARGET studio_common)
  add_subdirectory(studio)
endif()

# Plugin-ZomeRationalize's batch scripts (zome-studio -b, no window), when the studio is built.
if(TARGET zome-studio AND TARGET Plugin-ZomeRationalize)
  set(OUT "${CMAKE_CURRENT_BINARY_DIR}")
  foreach(script slots equality pick debugger inspector)
    configure_file("${PROJECT_SOURCE_DIR}/Plugin-ZomeRationalize/tests/${script}.ofs.in"
                   "${CMAKE_CURRENT_BINARY_DIR}/rationalize_${script}.ofs" @ONLY)
  endforeach()
  add_test(NAME studio.rationalize.slots
           COMMAND $<TARGET_FILE:zome-studio> -b "${CMAKE_CURRENT_BINARY_DIR}/rationalize_slots.ofs")
  add_test(NAME studio.rationalize.debugger
           COMMAND $<TARGET_FILE:zome-studio> -b "${CMAKE_CURRENT_BINARY_DIR}/rationalize_debugger.ofs")
  # The corrected case (--faces-tolerance 0.01) grows three times and keeps the third: the
  # studio's loop over the growths against the CLI's.
  add_test(NAME studio.rationalize.equality
           COMMAND sh -c "'$<TARGET_FILE:zome>' rationalize '${ZOME_MESHES}/nefertiti_disk.off' --faces 60 --seed-vertex 11 -o '${OUT}/rationalize_equality_cli.zome.json' --quiet && '$<TARGET_FILE:zome>' rationalize '${ZOME_MESHES}/nefertiti_disk.off' --faces 60 --seed-vertex 11 --improve 1 -o '${OUT}/rationalize_equality_improved_cli.zome.json' --quiet && '$<TARGET_FILE:zome>' rationalize '${ZOME_MESHES}/nefertiti_disk.off' --faces 60 --seed-vertex 11 --faces-tolerance 0.01 -o '${OUT}/rationalize_equality_corrected_cli.zome.json' --quiet && '$<TARGET_FILE:zome-studio>' -b '${CMAKE_CURRENT_BINARY_DIR}/rationalize_equality.ofs'")
  # The Inspector lists the repairs of a narrow growth; their number is the CLI's for the same options.
  set(_narrow "maxDepth=4,maxBranching=1,maxNodeDistance=100,rimOverhang=100")
  add_test(NAME studio.rationalize.inspector
           COMMAND sh -c "'$<TARGET_FILE:zome>' rationalize '${ZOME_MESHES}/hemisphere_disk.obj' --faces 60 --tries 1 --set ${_narrow} --report '${OUT}/rationalize_inspector_cli.json' -o '${OUT}/rationalize_inspector_cli.zome.json' --quiet && '$<TARGET_FILE:zome-studio>' -b '${CMAKE_CURRENT_BINARY_DIR}/rationalize_inspector.ofs' > '${OUT}/rationalize_inspector.out' && cat '${OUT}/rationalize_inspector.out' && n=$(grep -o '\"fixes\": [0-9]*' '${OUT}/rationalize_inspector_cli.json' | grep -o '[0-9]*$') && [ \"$n\" -gt 0 ] && grep -q \"fixes=$n listed\" '${OUT}/rationalize_inspector.out'")
  # docs/examples/rationalize_folder.ofs on a folder of one small surface (its folder, output and
  # scale substituted): it must write the vZome file, the parts list and the model of each surface.
  set(EX "${OUT}/rationalize_example")
  add_test(NAME studio.rationalize.example
           COMMAND sh -c "rm -rf '${EX}' && mkdir -p '${EX}/in' '${EX}/out' && cp '${ZOME_MESHES}/hemisphere_disk.obj' '${EX}/in/' && sed -e 's|var folder = \"data\";|var folder = \"${EX}/in\";|' -e 's|var out = \"/tmp\";|var out = \"${EX}/out\";|' -e 's|setFaces(300)|setFaces(40)|' '${PROJECT_SOURCE_DIR}/docs/examples/rationalize_folder.ofs' > '${EX}/run.ofs' && '$<TARGET_FILE:zome-studio>' -b '${EX}/run.ofs' && test -s '${EX}/out/hemisphere_disk.vZome' && test -s '${EX}/out/hemisphere_disk.csv' && test -s '${EX}/out/hemisphere_disk.zome.json'")
  # A surface that is not a disk (three boundary loops) grows in the studio as in the CLI: the
  # Session repairs it as `zome rationalize` repairs the file (tests/studio/scripts/repaired_grow.ofs.in).
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/studio/scripts/repaired_grow.ofs.in"
                 "${CMAKE_CURRENT_BINARY_DIR}/repaired_grow.ofs" @ONLY)
  add_test(NAME studio.rationalize.repaired
           COMMAND sh -c "'$<TARGET_FILE:zome>' rationalize '${ZOME_MESHES}/head_3loops.off' --faces 60 --tries 1 -o '${OUT}/repaired_grow_cli.zome.json' --quiet && '$<TARGET_FILE:zome-studio>' -b '${CMAKE_CURRENT_BINARY_DIR}/repaired_grow.ofs'")
  set_tests_properties(studio.rationalize.repaired PROPERTIES
                       LABELS studio ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
  # The pick needs a real viewer: under Xvfb, when it is installed.
  if(ZOME_XVFB_RUN)
    add_test(NAME studio.rationalize.pick
             COMMAND "${ZOME_XVFB_RUN}" -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:zome-studio> -b
                     "${CMAKE_CURRENT_BINARY_DIR}/rationalize_pick.ofs")
    set_tests_properties(studio.rationalize.pick PROPERTIES LABELS studio TIMEOUT 300)
  endif()
  set_tests_properties(studio.rationalize.slots studio.rationalize.debugger studio.rationalize.inspector studio.rationalize.equality studio.rationalize.example PROPERTIES
                       LABELS studio ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endif()

# Plugin-ZomeSymmetry's batch scripts: on each symmetric shared surface the studio's symmetry-mode
# model equals the CLI's about the studio's fitted plane (same options) and passes `zome check`;
# the slots' refusals.
if(TARGET zome-studio AND TARGET Plugin-ZomeSymmetry AND TARGET Plugin-ZomeRationalize)
  set(OUT "${CMAKE_CURRENT_BINARY_DIR}")
  configure_file("${PROJECT_SOURCE_DIR}/Plugin-ZomeSymmetry/tests/errors.ofs.in"
                 "${CMAKE_CURRENT_BINARY_DIR}/symmetry_errors.ofs" @ONLY)
  set(_symmetry_tests studio.symmetry.errors)
  foreach(SYM_MESH hemisphere_disk.obj suzanne_face_disk.obj nefertiti_disk.off)
    get_filename_component(SYM_NAME "${SYM_MESH}" NAME_WE)
    foreach(script fit grow)
      configure_file("${PROJECT_SOURCE_DIR}/Plugin-ZomeSymmetry/tests/${script}.ofs.in"
                     "${CMAKE_CURRENT_BINARY_DIR}/symmetry_${script}_${SYM_NAME}.ofs" @ONLY)
    endforeach()
    # fit.ofs prints the studio's plane; the CLI grows about it; grow.ofs compares; zome check.
    add_test(NAME studio.symmetry.grow.${SYM_NAME}
             COMMAND sh -c "rm -f '${OUT}/symmetry_studio_${SYM_NAME}.zome.json' '${OUT}/symmetry_cli_${SYM_NAME}.zome.json' && plane=$('$<TARGET_FILE:zome-studio>' -b '${CMAKE_CURRENT_BINARY_DIR}/symmetry_fit_${SYM_NAME}.ofs' 2>&1 | sed -n 's/^plane: //p') && echo \"studio plane: $plane\" && '$<TARGET_FILE:zome>' rationalize '${ZOME_MESHES}/${SYM_MESH}' --faces 60 --symmetry=$plane -o '${OUT}/symmetry_cli_${SYM_NAME}.zome.json' --quiet && '$<TARGET_FILE:zome-studio>' -b '${CMAKE_CURRENT_BINARY_DIR}/symmetry_grow_${SYM_NAME}.ofs' && '$<TARGET_FILE:zome>' check '${OUT}/symmetry_studio_${SYM_NAME}.zome.json'")
    list(APPEND _symmetry_tests studio.symmetry.grow.${SYM_NAME})
  endforeach()
  # Refusals are error lines: the script runs to its end and the host exits 1 (docs/studio.md);
  # exactly one line per refused call: 11 of zomesymmetry, 1 of zomerationalize (the asymmetric
  # bunny's growth, naming the residual).
  add_test(NAME studio.symmetry.errors
           COMMAND sh -c "'$<TARGET_FILE:zome-studio>' -b '${CMAKE_CURRENT_BINARY_DIR}/symmetry_errors.ofs' >'${OUT}/symmetry_errors.out' 2>&1; rc=$?; cat '${OUT}/symmetry_errors.out'; [ $rc -eq 1 ] && grep -q 'zomesymmetry errors ok' '${OUT}/symmetry_errors.out' && [ $(grep -c '^error: zomesymmetry[.]' '${OUT}/symmetry_errors.out') -eq 11 ] && [ $(grep -c '^error: zomerationalize' '${OUT}/symmetry_errors.out') -eq 1 ] && [ $(grep -c '^error: ' '${OUT}/symmetry_errors.out') -eq 12 ] && grep '^error: zomerationalize' '${OUT}/symmetry_errors.out' | grep -q 'not mirror symmetric enough'")
  set_tests_properties(${_symmetry_tests} PROPERTIES
                       LABELS studio ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endif()

# Plugin-ZomeSymmetry in the real window (under xvfb-run; skips without a display): the aligned
# Zome plane's overlay and pixels, the "symmetryMove" drag mode with QTest mouse events.
if(TARGET zome_studio_host AND TARGET studio_viewer AND TARGET Plugin-ZomeSymmetry AND TARGET Plugin-ZomeRationalize)
  find_package(Qt5 COMPONENTS Widgets Test REQUIRED)
  add_executable(test_symmetry_gui "${PROJECT_SOURCE_DIR}/Plugin-ZomeSymmetry/tests/symmetry_gui_test.cpp"
                                   "${CMAKE_CURRENT_SOURCE_DIR}/studio/gui/gui_test_main.cpp")
  target_link_libraries(test_symmetry_gui PRIVATE zome_studio_host GTest::gtest Qt5::Test)
  target_include_directories(test_symmetry_gui PRIVATE "${PROJECT_SOURCE_DIR}")
  target_compile_definitions(test_symmetry_gui PRIVATE
    ZOME_MESHES="${ZOME_MESHES}"
    ZOME_STUDIO_PLUGINS="${ZOME_STUDIO_PLUGIN_DIR}")
  add_dependencies(test_symmetry_gui Plugin-ZomeExport Plugin-ZomeRationalize Plugin-ZomeSymmetry)
  zome_display_test(studio.symmetry.gui test_symmetry_gui 1600x1200)
endif()

# A short deterministic fuzzing run (fuzz/run_fuzz.sh: 12000 inputs per libFuzzer target from a
# fixed seed, in its own clang build folder) when clang is installed; skipped (exit 77) otherwise.
find_program(ZOME_CLANGXX clang++)
if(ZOME_CLANGXX)
  add_test(NAME fuzz_short COMMAND bash "${PROJECT_SOURCE_DIR}/fuzz/run_fuzz.sh" "${PROJECT_BINARY_DIR}/fuzz-clang" 12000)
  set_tests_properties(fuzz_short PROPERTIES LABELS fuzz TIMEOUT 1200 SKIP_RETURN_CODE 77)
endif()
