// A shared library named like a plugin that exports no manifest.
namespace {
int Unused() { return 0; }
}  // namespace
int (*gig_test_not_a_plugin_keep)() = &Unused;
