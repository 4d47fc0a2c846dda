# Run by ctest after the tests (CTEST_CUSTOM_POST_TEST): ctest names skipped tests but never shows
# their output, so the client checks leave their reason in NOTES (one file per skipped test).
file(GLOB notes "${NOTES}/*.txt")
foreach(note IN LISTS notes)
  file(READ "${note}" text)
  string(STRIP "${text}" text)
  message("${text}")
endforeach()
