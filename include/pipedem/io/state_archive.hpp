#pragma once
/// \file
/// \brief Binary archives of a run's whole state, for checkpoints. A class lists its state once, in
/// `template <class Archive> void state(Archive& ar)` calling `ar(member, ...)`; the same list
/// writes (StateWriter) and reads (StateReader), so the two cannot drift apart. Values are stored
/// as their bytes (a checkpoint is read back by the same build on the same machine: it restarts a
/// run, it is not an exchange format); sizes are checked against a limit on reading.
#include <cstdint>
#include <array>
#include <cstring>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "pipedem/core/errors.hpp"

namespace pipedem::io {

namespace detail {
template <class T>
struct is_eigen_dense : std::is_base_of<Eigen::DenseBase<T>, T> {};
/// An Eigen matrix or vector whose size is set at run time (stored with its shape).
template <class T>
constexpr bool is_dynamic_eigen() {
  if constexpr (is_eigen_dense<T>::value)
    return T::SizeAtCompileTime == Eigen::Dynamic;
  else
    return false;
}
template <class T>
struct is_std_array : std::false_type {};
template <class E, std::size_t N>
struct is_std_array<std::array<E, N>> : std::true_type {};
/// A std::vector or std::string (stored with its size), not an Eigen type nor a std::array.
template <class T>
constexpr bool is_sized_list() {
  return requires(T& t) { typename T::value_type; t.size(); t.data(); } && !is_eigen_dense<T>::value && !is_std_array<T>::value;
}
}  // namespace detail

class StateWriter {
 public:
  explicit StateWriter(std::ostream& out) : out_(out) {}
  template <class... T>
  void operator()(const T&... values) {
    (put(values), ...);
  }

 private:
  template <class T>
  void put(const T& v) {
    if constexpr (requires(T& t) { t.state(*this); }) {
      const_cast<T&>(v).state(*this);  // state() lists the members; writing only reads them
    } else if constexpr (detail::is_std_array<T>::value && requires(typename T::value_type& e) { e.state(*this); }) {
      for (const auto& e : v) put(e);
    } else if constexpr (detail::is_dynamic_eigen<T>()) {
      const std::int64_t rows = v.rows(), cols = v.cols();
      raw(&rows, sizeof rows);
      raw(&cols, sizeof cols);
      raw(v.data(), sizeof(typename T::Scalar) * static_cast<std::size_t>(v.size()));
    } else if constexpr (requires { typename T::value_type; v.size(); v.data(); } && !std::is_same_v<T, std::string> &&
                         !detail::is_std_array<T>::value) {
      const std::int64_t n = static_cast<std::int64_t>(v.size());
      raw(&n, sizeof n);
      using E = typename T::value_type;
      if constexpr (requires(E& e) { e.state(*this); } || detail::is_sized_list<E>())
        for (const auto& e : v) put(e);  // objects with a state, or lists (the rows of a table)
      else
        raw(v.data(), sizeof(E) * v.size());
    } else if constexpr (std::is_same_v<T, std::string>) {
      const std::int64_t n = static_cast<std::int64_t>(v.size());
      raw(&n, sizeof n);
      raw(v.data(), v.size());
    } else {
      static_assert(std::is_standard_layout_v<T>, "a checkpointed value must be plain data or list its state()");
      raw(&v, sizeof v);
    }
  }
  void raw(const void* p, std::size_t n) { out_.write(static_cast<const char*>(p), static_cast<std::streamsize>(n)); }
  std::ostream& out_;
};

class StateReader {
 public:
  StateReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}
  template <class... T>
  void operator()(T&... values) {
    (get(values), ...);
  }

 private:
  template <class T>
  void get(T& v) {
    if constexpr (requires(T& t) { t.state(*this); }) {
      v.state(*this);
    } else if constexpr (detail::is_std_array<T>::value && requires(typename T::value_type& e) { e.state(*this); }) {
      for (auto& e : v) get(e);
    } else if constexpr (detail::is_dynamic_eigen<T>()) {
      std::int64_t rows = 0, cols = 0;
      raw(&rows, sizeof rows);
      raw(&cols, sizeof cols);
      if (T::RowsAtCompileTime != Eigen::Dynamic && rows != T::RowsAtCompileTime) fail("a matrix of the stored shape");
      if (rows < 0 || cols < 0 || rows * cols > max_elements) fail("a matrix size below 2^31");
      v.resize(rows, cols);
      raw(v.data(), sizeof(typename T::Scalar) * static_cast<std::size_t>(v.size()));
    } else if constexpr (requires { typename T::value_type; v.size(); v.data(); } && !std::is_same_v<T, std::string> &&
                         !detail::is_std_array<T>::value) {
      std::int64_t n = 0;
      raw(&n, sizeof n);
      if (n < 0 || n > max_elements) fail("a list size below 2^31");
      using E = typename T::value_type;
      if constexpr (requires(E& e) { e.state(*this); }) {
        // objects with a state of their own (pipe elements) are built by the scene: read into them
        if (static_cast<std::size_t>(n) != v.size()) fail("as many " + std::to_string(v.size()) + " objects as the scene has (it holds " + std::to_string(n) + ")");
        for (auto& e : v) get(e);
      } else if constexpr (detail::is_sized_list<E>()) {  // lists of lists: each as stored
        v.resize(static_cast<std::size_t>(n));
        for (auto& e : v) get(e);
      } else {
        v.resize(static_cast<std::size_t>(n));
        raw(v.data(), sizeof(E) * v.size());
      }
    } else if constexpr (std::is_same_v<T, std::string>) {
      std::int64_t n = 0;
      raw(&n, sizeof n);
      if (n < 0 || n > 1 << 20) fail("a string below 1 MiB");
      v.resize(static_cast<std::size_t>(n));
      raw(v.data(), v.size());
    } else {
      static_assert(std::is_standard_layout_v<T>, "a checkpointed value must be plain data or list its state()");
      raw(&v, sizeof v);
    }
  }
  void raw(void* p, std::size_t n) {
    if (!in_.read(static_cast<char*>(p), static_cast<std::streamsize>(n))) fail("more bytes (the file ends early)");
  }
  [[noreturn]] void fail(const std::string& what) const { throw input_error("checkpoint", name_, what); }
  static constexpr std::int64_t max_elements = std::int64_t{1} << 31;
  std::istream& in_;
  std::string name_;
};

}  // namespace pipedem::io
