// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberArrayChoice.h
 * @brief Which two arrays a fiber surface uses when the user named none or the same one twice
 * (plain C++), shared by the representation (on the data) and the GUI panel (on ParaView's
 * data information), so that both always pick the same pair.
 */
#ifndef FiberArrayChoice_h
#define FiberArrayChoice_h

#include <string>
#include <vector>

namespace fibersurfaces
{
/**
 * `candidates`: the dataset's single-component numeric point arrays, in its order. An empty
 * names[0] takes the first candidate other than names[1]. An empty names[1], or one equal to
 * names[0] (ParaView's array domain gives both properties the same default when the data has
 * no f1/f2), takes the first candidate other than names[0], and stays as it was when there is
 * none (one field: both use it). A name left empty means there was nothing to choose.
 */
inline void ChooseFiberArrays(const std::vector<std::string>& candidates, std::string names[2])
{
  auto firstOtherThan = [&](const std::string& exclude) {
    for (const std::string& name : candidates)
    {
      if (name != exclude)
      {
        return name;
      }
    }
    return std::string();
  };
  if (names[0].empty())
  {
    names[0] = firstOtherThan(names[1]);
  }
  if (names[1].empty() || names[1] == names[0])
  {
    const std::string other = firstOtherThan(names[0]);
    if (!other.empty() || names[1].empty())
    {
      names[1] = other;
    }
  }
}
}

#endif
