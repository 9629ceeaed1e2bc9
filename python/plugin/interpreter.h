// The Python interpreter the python: plugins call into, and the objects they
// hold. Inside a Python program (gig.run) it is that program's interpreter;
// in the gig program it is started on first use (without Python's signal
// handlers, so gig's own SIGINT/SIGTERM handling stays), finds gig's own
// package (so that a plugin can `import gig`) and is never finalised.
// The GIL is held only while Python code runs, never across gig's own work;
// the run is serial, so there is never a second caller waiting.
//
// Ctrl-C: in a Python program, Python's handler raises KeyboardInterrupt in
// the method under way; in the gig program, gig's handler sets the process's
// stop flag, and while a method runs a watcher passes that on to it as
// KeyboardInterrupt (within 20 ms, once the method runs Python code again: a
// method that never returns is stopped too). Either way the run stops as on
// any stop request: status "interrupted", gig run exits 128 + the signal.
#pragma once

#include <pybind11/pybind11.h>

#include <functional>
#include <memory>
#include <string>

namespace gig::python {

namespace py = pybind11;

// Starts the interpreter if the process has none (then releases the GIL).
void EnsureInterpreter();

// A reference to a Python object that may be dropped without the GIL: its
// destructor takes the GIL (and leaks the reference once Python is gone).
class PyRef {
 public:
  explicit PyRef(py::object object) : object_(std::move(object)) {}
  ~PyRef();
  PyRef(const PyRef&) = delete;
  PyRef& operator=(const PyRef&) = delete;
  const py::object& get() const { return object_; }  // use with the GIL held

 private:
  py::object object_;
};

// A Python exception as one line of text with its traceback's last frames.
std::string Describe(const py::error_already_set& error);

// Held (with the GIL) while gig calls a plugin's method: a stop request of
// the process reaches it as KeyboardInterrupt. Throws gig::Interrupted at
// once when the process was asked to stop before the call.
class PythonCall {
 public:
  PythonCall();
  ~PythonCall();
  PythonCall(const PythonCall&) = delete;
  PythonCall& operator=(const PythonCall&) = delete;
};

// `error` as gig reports it: KeyboardInterrupt as gig::Interrupted (the
// process's stop signal, else SIGINT), anything else as gig::Error with
// `context` ("python:m.C.update raised ") before the exception's text.
[[noreturn]] void RethrowPythonError(const py::error_already_set& error, const std::string& context);

}  // namespace gig::python
