#pragma once
/// \file
/// \brief `pipedem::none`: the empty policy that removes a slot's physics at compile time.
#include <type_traits>

namespace pipedem {

/// \brief Put in any policy slot to leave that physics out: no storage, no loop, no branch.
struct none {
  /// An empty history, so that storage that follows from a composition shrinks to nothing.
  struct history_type {};
};

template <class T>
inline constexpr bool is_none_v = std::is_same_v<std::remove_cvref_t<T>, none>;

}  // namespace pipedem
