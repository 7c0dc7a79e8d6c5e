# `hdstylized serve` in a real browser: Debian's Chromium, headless, through chromedriver and
# Selenium (python3-selenium), with real mouse drags and clicks (browser_test.py). One ctest
# test per case; each starts its own server and browser.
foreach(case DemoTest.test_page_shows_a_render_of_the_demo
             DemoTest.test_dragging_the_key_light_changes_the_image_and_relights
             DemoTest.test_ramp_colour_shows_and_undo_restores_the_image_exactly
             DemoTest.test_the_outline_checkbox_turns_the_ink_off_and_undo_brings_it_back
             DemoTest.test_a_width_curve_loses_its_points_and_undo_restores_them
             DemoTest.test_malformed_messages_and_path_traversal_are_refused
             PaintTest.test_a_boundary_stroke_lights_a_patch_saved_and_rendered_the_same
             ReloadTest.test_a_stage_changed_on_disk_is_reloaded)
  add_test(NAME Serve.${case}
    COMMAND /usr/bin/python3 -W ignore ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py ${case}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Serve.${case} PROPERTIES LABELS "serve;browser" TIMEOUT 240
    ENVIRONMENT "HDS_BIN=$<TARGET_FILE:hdstylized>;HDS_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endforeach()
