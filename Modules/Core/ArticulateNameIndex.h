/**
 * @file ArticulateNameIndex.h
 * @brief The value of an option given by name: a name's index in its list of names.
 *
 * The classes that take a choice by name as well as by number (a channel, an
 * SVD method, a concatenation cost: `GetChannelFromName` and the like) list
 * the names in the order of their values. Not wrapped: a plain C++ helper of
 * Core.
 */
#ifndef ArticulateNameIndex_h
#define ArticulateNameIndex_h

#include <cstddef> // For std::size_t
#include <string>  // For std::string

namespace articulate
{
/// The index of `name` in `names`, -1 where it is none of them.
template <std::size_t N>
int NameIndex(const std::string& name, const char* const (&names)[N])
{
  for (std::size_t i = 0; i < N; ++i)
  {
    if (name == names[i])
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}
} // namespace articulate

#endif
