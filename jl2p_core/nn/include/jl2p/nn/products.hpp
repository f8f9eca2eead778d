// Matrix products of the layers through the active kernel set (jl2p/nn/kernels.hpp):
//   assign_product(c, a, b)      c = a b      (c is resized when it is a plain matrix)
//   add_product(c, a, b)         c += a b
// with an optional factor alpha, where a and b are matrices, maps, blocks or their .transpose().
// Like Eigen's c.noalias() = a * b, an operand must not overlap c. Also the views of Eigen
// operands that the cells' kernels take.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "jl2p/nn/kernels.hpp"
#include "jl2p/nn/tensor.hpp"

namespace jl2p::nn {

// The kernel view of a column-major Eigen matrix, map or block with unit inner stride.
template <typename X>
auto kernel_view(X&& x) {
  using Plain = std::remove_cvref_t<X>;
  static_assert(!Plain::IsRowMajor, "kernels take column-major matrices");
  using Scalar = std::remove_pointer_t<decltype(x.data())>;
  if (x.innerStride() != 1) throw std::logic_error("kernel_view: inner stride is not 1");
  return kernels::View<Scalar>{x.data(), x.rows(), x.cols(),
                               std::max<Index>(x.outerStride(), x.rows())};
}

namespace detail {

template <typename Scalar>
struct ProductOperand {
  kernels::ConstView<Scalar> view;
  bool transposed;
  Index rows() const { return transposed ? view.cols : view.rows; }
  Index cols() const { return transposed ? view.rows : view.cols; }
};

template <typename Scalar, typename X>
ProductOperand<Scalar> product_operand(const X& x) {
  return {kernel_view(x), false};
}
template <typename Scalar, typename X>
ProductOperand<Scalar> product_operand(const Eigen::Transpose<X>& x) {
  return {kernel_view(x.nestedExpression()), true};
}

template <typename Dst, typename A, typename B, typename Scalar>
void product(Dst&& c, const A& a_expr, const B& b_expr, Scalar alpha, bool accumulate) {
  const ProductOperand<Scalar> a = product_operand<Scalar>(a_expr);
  const ProductOperand<Scalar> b = product_operand<Scalar>(b_expr);
  if constexpr (std::is_same_v<std::remove_cvref_t<Dst>, Matrix<Scalar>> ||
                std::is_same_v<std::remove_cvref_t<Dst>, Vector<Scalar>>) {
    if (!accumulate) c.resize(a.rows(), b.cols());
  }
  if (a.cols() != b.rows() || c.rows() != a.rows() || c.cols() != b.cols()) {
    throw std::logic_error("matrix product of " + std::to_string(a.rows()) + " x " +
                           std::to_string(a.cols()) + " and " + std::to_string(b.rows()) + " x " +
                           std::to_string(b.cols()) + " into " + std::to_string(c.rows()) + " x " +
                           std::to_string(c.cols()));
  }
  kernels::active().functions<Scalar>().gemm(
      {kernel_view(c), a.view, a.transposed, b.view, b.transposed, alpha, accumulate});
}

}  // namespace detail

template <typename Dst, typename A, typename B>
void assign_product(Dst&& c, const A& a, const B& b,
                    typename std::remove_cvref_t<Dst>::Scalar alpha = 1) {
  detail::product(std::forward<Dst>(c), a, b, alpha, false);
}

template <typename Dst, typename A, typename B>
void add_product(Dst&& c, const A& a, const B& b,
                 typename std::remove_cvref_t<Dst>::Scalar alpha = 1) {
  detail::product(std::forward<Dst>(c), a, b, alpha, true);
}

}  // namespace jl2p::nn
