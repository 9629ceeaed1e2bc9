/* A stand-in for a real dependency (libyaml-cpp, libsdp, ...): copied into
 * the working directory under that library's name, it appends a line to the
 * file named by GIG_TEST_CWD_MARKER as soon as the dynamic loader maps it. */
#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

__attribute__((constructor)) static void SayLoaded(void) {
  const char* marker = getenv("GIG_TEST_CWD_MARKER");
  if (marker == NULL) return;
  int fd = open(marker, O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) return;
  static const char kLine[] = "a library from the working directory was loaded\n";
  if (write(fd, kLine, sizeof kLine - 1) < 0) { /* nothing to do */ }
  close(fd);
}
