# The viewer's data: pages, the strategy graph as SVG, the robot's assets, execution files read
# back, and what a page embeds of a plan and an execution. The page itself is tested in chromium
# (viewer/web/test, the ctest entry viewer_page_tests).
file(GLOB viewer_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
stratagem_test(viewer_tests
  SOURCES ${viewer_test_sources} ${STRATAGEM_TEMP_DIR}
  LIBS stratagem::api stratagem::viewer stratagem::validation)

# The pages in headless chromium: every shipped strategy planned and drawn, the WAM, an execution
# and a report (tests/viewer/page_tests.sh; 77, chromium cannot start, is a skip).
if(STRATAGEM_VIEWER)
  add_test(NAME viewer_page_tests
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/page_tests.sh $<TARGET_FILE:stratagem>)
  set_tests_properties(viewer_page_tests PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200)
endif()
