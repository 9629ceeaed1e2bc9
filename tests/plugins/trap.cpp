// A well-formed plugin library that says when it is loaded: its constructor
// appends a line to the file named by GIG_TEST_TRAP_MARKER. Tests put it on
// the search path to prove that a library no config names is never loaded.
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "gig/plugin.h"

namespace {

__attribute__((constructor)) void SayLoaded() {
  if (const char* marker = std::getenv("GIG_TEST_TRAP_MARKER")) {
    if (std::FILE* file = std::fopen(marker, "a")) {
      std::fputs("libgig-test-trap.so loaded\n", file);
      std::fclose(file);
    }
  }
}

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-test-trap";
  gig::PluginSpec spec;
  spec.name = "test-trap-widget";
  spec.kind = "widget";
  spec.version = "1.0.0";
  spec.summary = "writes a marker file when its library is loaded (tests only)";
  spec.factory = [](const gig::CreateContext&) { return std::make_unique<gig::PluginObject>(); };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
