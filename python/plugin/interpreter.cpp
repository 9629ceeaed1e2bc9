#include "interpreter.h"

#include <dlfcn.h>
#include <pythread.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <thread>

#include "gig/error.h"
#include "gig/stopping.h"

// Set by CMake (plugin/CMakeLists.txt); empty in a tree configured before.
#ifndef GIG_PYTHON_PACKAGE_FROM_BUILD_PLUGINS
#define GIG_PYTHON_PACKAGE_FROM_BUILD_PLUGINS ""
#define GIG_PYTHON_PACKAGE_FROM_INSTALLED_PLUGINS ""
#endif

namespace gig::python {

namespace {

// The folder holding gig's package `gig`, found from this library's folder:
// the build tree's (build/lib/gig/plugins -> build/python) or the install
// prefix's (P/lib/gig/plugins -> P/lib/python3.x/dist-packages). Empty when
// neither has it.
std::string PackageFolder() {
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&PackageFolder), &info) == 0 || info.dli_fname == nullptr) return "";
  namespace fs = std::filesystem;
  const fs::path here = fs::path(info.dli_fname).parent_path();
  for (const char* relative : {GIG_PYTHON_PACKAGE_FROM_BUILD_PLUGINS, GIG_PYTHON_PACKAGE_FROM_INSTALLED_PLUGINS}) {
    if (*relative == '\0') continue;
    std::error_code error;
    const fs::path folder = fs::weakly_canonical(here / relative, error);
    if (!error && fs::is_regular_file(folder / "gig" / "__init__.py", error)) return folder.string();
  }
  return "";
}

// Last on sys.path: the user's modules (PYTHONPATH) come first.
void AddPackageFolder() {
  const std::string folder = PackageFolder();
  if (folder.empty()) return;
  py::list path = py::module_::import("sys").attr("path");
  if (!path.contains(folder)) path.append(folder);
}

// The method under way (the thread running it, and how deep), for the watcher.
struct Watch {
  std::mutex mutex;
  std::condition_variable changed;
  bool started = false;  // only in the gig program: there Python sees no signal itself
  int depth = 0;
  unsigned long thread = 0;
  long call = 0;  // counts calls, so that a stop is passed on once per call
};

Watch& TheWatch() {
  static Watch* watch = new Watch();  // never destroyed: the watcher outlives main
  return *watch;
}

// While a method runs, looks at the stop flag every 20 ms; once it is set,
// raises KeyboardInterrupt in the method's thread (with the GIL, so the call
// is still the one under way).
void WatchForStops() {
  Watch& w = TheWatch();
  std::unique_lock<std::mutex> lock(w.mutex);
  long passed_on = -1;
  for (;;) {
    w.changed.wait(lock, [&] { return w.depth > 0 && w.call != passed_on; });
    while (w.depth > 0 && !StopRequested()) w.changed.wait_for(lock, std::chrono::milliseconds(20));
    if (w.depth == 0) continue;
    const long call = w.call;
    passed_on = call;
    lock.unlock();
    {
      py::gil_scoped_acquire gil;
      std::lock_guard<std::mutex> again(w.mutex);
      if (w.depth > 0 && w.call == call) PyThreadState_SetAsyncExc(w.thread, PyExc_KeyboardInterrupt);
    }
    lock.lock();
  }
}

}  // namespace

void EnsureInterpreter() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (Py_IsInitialized()) return;
    Py_InitializeEx(0);  // 0: no signal handlers of Python's
    {
      py::list argv;
      argv.append("gig");
      py::module_::import("sys").attr("argv") = argv;
      AddPackageFolder();
    }
    PyEval_SaveThread();  // the GIL is taken around each call into Python
    TheWatch().started = true;
    std::thread(WatchForStops).detach();
    // Never finalised, so what Python code printed is flushed at exit here.
    std::atexit([] {
      py::gil_scoped_acquire gil;
      for (const char* stream : {"stdout", "stderr"}) {
        try {
          py::module_::import("sys").attr(stream).attr("flush")();
        } catch (const py::error_already_set&) {
        }
      }
    });
  });
}

PyRef::~PyRef() {
  if (!object_) return;
  if (!Py_IsInitialized()) {
    object_.release();  // the interpreter is gone: nothing to drop it into
    return;
  }
  py::gil_scoped_acquire gil;
  object_ = py::object();
}

std::string Describe(const py::error_already_set& error) {
  std::string text = error.what();
  // pybind11 appends the traceback after a blank line ("\n\nAt:\n  file(line): f").
  for (char& c : text)
    if (c == '\n') c = ' ';
  return text;
}

PythonCall::PythonCall() {
  ThrowIfStopRequested();
  Watch& w = TheWatch();
  if (!w.started) return;
  std::lock_guard<std::mutex> lock(w.mutex);
  if (w.depth++ == 0) {
    w.thread = PyThread_get_thread_ident();
    ++w.call;
  }
  w.changed.notify_all();
}

PythonCall::~PythonCall() {
  Watch& w = TheWatch();
  if (!w.started) return;
  std::lock_guard<std::mutex> lock(w.mutex);
  --w.depth;
  w.changed.notify_all();
}

void RethrowPythonError(const py::error_already_set& error, const std::string& context) {
  if (error.matches(PyExc_KeyboardInterrupt)) {
    const int signal = ProcessStopFlag().load();
    throw Interrupted(signal != 0 ? signal : SIGINT);
  }
  throw Error(context + Describe(error));
}

}  // namespace gig::python
