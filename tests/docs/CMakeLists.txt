# Numbers quoted in the docs come from scripts that regenerate them
# (docs/numbers/); these tests fail when the docs drift from what gig gives.
# Release only: a sanitizer build's floating point may differ in the last
# printed digit, and the numbers are documented as Release measurements.
if(GIG_SANITIZE OR NOT TARGET gig_mas_connectivity OR NOT TARGET gig_jamming OR NOT TARGET gig_csdp)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME DocsNumbers.ModelSection14DesignsTablesAreWhatGigDesignsGives
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/numbers/designs_tables.py
          $<TARGET_FILE:gig> --check)
set_tests_properties(DocsNumbers.ModelSection14DesignsTablesAreWhatGigDesignsGives
  PROPERTIES ENVIRONMENT "GIG_PLUGIN_PATH=")
