# What gig loads: no library from the working directory, RUNPATHs without
# empty or relative entries in the build and the install tree.

# A stand-in dependency that says when it is loaded (cwd_library_test.sh).
add_library(gig_test_cwd_fake SHARED cwd_fake.c)
set_target_properties(gig_test_cwd_fake PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/cwd-fake
  INSTALL_RPATH "")  # it needs only libc
# Never sanitized: it is also preloaded into /bin/true, where a fake that
# needs the ASan runtime would fail ("ASan runtime does not come first").
foreach(property COMPILE_OPTIONS LINK_OPTIONS)
  get_target_property(options gig_test_cwd_fake ${property})
  if(options)
    list(FILTER options EXCLUDE REGEX "^-fsanitize|^-fno-sanitize")
    set_target_properties(gig_test_cwd_fake PROPERTIES ${property} "${options}")
  endif()
endforeach()

add_test(NAME Loading.BuildTreeRunpathHasNoEmptyOrRelativeEntry
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_runpath.sh
    --expect libgig.so --expect gig --expect gig-plugin-index --expect libgig-csdp.so
    --expect libgig-csdp-engine.so
    --expect libgig-test-good.so
    ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/lib ${CMAKE_BINARY_DIR}/tests)
add_test(NAME Loading.InstallTreeRunpathHasNoEmptyOrRelativeEntry
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_runpath_test.sh
    ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/check_runpath.sh)
add_test(NAME Loading.NoLibraryFromTheWorkingDirectory
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cwd_library_test.sh
    ${CMAKE_BINARY_DIR} $<TARGET_FILE:gig_test_cwd_fake>)
set_tests_properties(Loading.NoLibraryFromTheWorkingDirectory PROPERTIES TIMEOUT 120)
