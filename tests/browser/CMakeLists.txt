# report.html in headless Chromium (label browser): the animation renders, the slider moves
# the frame, the page fetches nothing. Skipped, with a message, where chromium is absent.
if(NOT TARGET monopod_cli)
  return()
endif()
# The figure scripts need matplotlib: Debian's python3 first (as scripts/quickstart.sh).
find_program(MONOPOD_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(MONOPOD_PYTHON3 python3)
if(NOT MONOPOD_PYTHON3)
  return()
endif()
function(monopod_browser_test scenario animation)
  add_test(NAME browser:report_${scenario}
           COMMAND ${MONOPOD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py $<TARGET_FILE:monopod_cli>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/out/${scenario} ${scenario} ${animation} ${ARGN})
  set_tests_properties(browser:report_${scenario} PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 600)
endfunction()
monopod_browser_test(springy-leg dip)
monopod_browser_test(hosm-spring-failure dip)
monopod_browser_test(frank-hopping frank --set hops_in_place=4 --set hops_forward=4)
monopod_browser_test(damped-oscillator oscillator)
monopod_browser_test(hosm-landing-map none --set cx_steps=3 --set speed_steps=1 --set speed_min=5 --set speed_max=5)
