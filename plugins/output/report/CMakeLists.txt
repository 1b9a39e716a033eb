set(OVOID_REPORT_SOURCES report_writer.cpp report_html.cpp report_plots.cpp report_fluidization.cpp side_view.cpp monitor_history.cpp)
ovoid_add_plugin(report SOURCES report.cpp ${OVOID_REPORT_SOURCES} LIBRARIES ovoid_output_plots)

if(OVOID_TESTS)
  ovoid_add_test(test_output_report SOURCES test_report.cpp test_report_state.cpp ${OVOID_REPORT_SOURCES}
                 LABELS unit PLUGINS report LIBRARIES ovoid_output_plots)
  # Renders report pages in headless Chromium (skipped when /usr/bin/chromium is
  # absent) and decodes the screenshots with libpng (Debian libpng-dev).
  find_package(PNG)
  if(PNG_FOUND)
    ovoid_add_test(test_output_report_browser SOURCES test_report_browser.cpp ${OVOID_REPORT_SOURCES}
                   LABELS integration PLUGINS report hertz-mindlin plug-flow holzer-sommerfeld
                   LIBRARIES ovoid_output_plots PNG::PNG TIMEOUT 120)
  else()
    message(STATUS "report: libpng not found, test_output_report_browser is not built")
  endif()
endif()
