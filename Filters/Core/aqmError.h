// Errors raised by the core: the VTK layer turns them into vtkErrorMacro and an empty output, the
// command line into a message and a non-zero exit. The core never prints or exits.
#ifndef aqmError_h
#define aqmError_h

#include <stdexcept>
#include <string>

namespace aqm
{
/// Bad input (geometry or metric) or a request that cannot be met; the message names what is wrong.
class InputError : public std::runtime_error
{
public:
  explicit InputError(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

/// The user aborted the computation (vtkAlgorithm::AbortExecute).
class Aborted : public std::runtime_error
{
public:
  Aborted()
    : std::runtime_error("aborted")
  {
  }
};
}

#endif
