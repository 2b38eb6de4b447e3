// Checks for the Core tests: each failing check prints where and what, and the
// test returns EXIT_FAILURE at the end.
#ifndef ArticulateTestCheck_h
#define ArticulateTestCheck_h

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>

#define ARTICULATE_CHECK(failures, condition, what)                                                \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " << #condition << " -- "       \
                << what << "\n";                                                                   \
      ++(failures);                                                                                \
    }                                                                                              \
  } while (false)

namespace articulate_test
{
// VTK_SKIP_RETURN_CODE of vtkTesting.h.
constexpr int SkipReturnCode = 125;

inline bool FileExists(const std::string& path)
{
  struct stat s;
  return ::stat(path.c_str(), &s) == 0;
}

inline std::string SharedData(const std::string& relative)
{
  return std::string(ARTICULATE_SHARED_DATA_DIR) + "/" + relative;
}

inline std::string Output(const std::string& name)
{
  return std::string(ARTICULATE_TEST_OUTPUT_DIR) + "/" + name;
}

/// The message of the std::runtime_error `f` throws, "" when it throws none.
template <typename F>
std::string ErrorOf(F&& f)
{
  try
  {
    f();
  }
  catch (const std::runtime_error& e)
  {
    return e.what();
  }
  return "";
}
} // namespace articulate_test

#endif
