#include "auvnet/learn/linear.h"

#include <ATen/autocast_mode.h>

#include <string>
#include <unordered_map>

#include "auvnet/learn/error.h"

#ifdef AUVNET_HAVE_ONEDNN
#include <oneapi/dnnl/dnnl.hpp>
#endif

namespace auvnet::learn {

#ifdef AUVNET_HAVE_ONEDNN

namespace {

// oneDNN takes its thread count from OpenMP, as LibTorch's own kernels do (torch::set_num_threads).
const dnnl::engine& cpu_engine() {
  static const dnnl::engine engine(dnnl::engine::kind::cpu, 0);
  return engine;
}

dnnl::memory::desc row_major(int64_t rows, int64_t cols) {
  return dnnl::memory::desc({rows, cols}, dnnl::memory::data_type::f32, dnnl::memory::dims{cols, 1});
}

dnnl::memory memory(const dnnl::memory::desc& desc, const torch::Tensor& t) {
  return dnnl::memory(desc, cpu_engine(), t.data_ptr<float>());
}

// y [P, out] = act(x W^T + b) as one oneDNN matmul: the bias and the activation are applied as the
// product is written, instead of in passes of their own over the 64 MiB output.
void matmul(const torch::Tensor& x, const torch::Tensor& w, const c10::optional<torch::Tensor>& bias, Activation activation,
            torch::Tensor& y) {
  const int64_t rows = x.size(0), in = x.size(1), out = w.size(0);
  const dnnl::memory::desc src = row_major(rows, in), dst = row_major(rows, out), bias_desc = row_major(1, out);
  // W [out, in] row-major is the weights matrix [in, out] with strides (1, in): no transpose copy.
  const dnnl::memory::desc weights({in, out}, dnnl::memory::data_type::f32, dnnl::memory::dims{1, in});
  dnnl::post_ops post;
  if (activation == Activation::leaky_relu) post.append_eltwise(1.0f, dnnl::algorithm::eltwise_relu, kLeakySlope, 0.0f);
  dnnl::primitive_attr attributes;
  attributes.set_post_ops(post);
  const auto desc = bias ? dnnl::matmul::desc(src, weights, bias_desc, dst) : dnnl::matmul::desc(src, weights, dst);
  std::unordered_map<int, dnnl::memory> args{
      {DNNL_ARG_SRC, memory(src, x)}, {DNNL_ARG_WEIGHTS, memory(weights, w)}, {DNNL_ARG_DST, memory(dst, y)}};
  if (bias) args.emplace(DNNL_ARG_BIAS, memory(bias_desc, *bias));
  dnnl::stream stream(cpu_engine());
  dnnl::matmul(dnnl::matmul::primitive_desc(desc, attributes, cpu_engine())).execute(stream, args);
  stream.wait();
}

// C [m, n] = op(A) op(B), all row-major and contiguous.
void sgemm(char trans_a, char trans_b, int64_t m, int64_t n, int64_t k, const torch::Tensor& a, const torch::Tensor& b,
           torch::Tensor& c) {
  const int64_t lda = trans_a == 'N' ? k : m, ldb = trans_b == 'N' ? n : k;
  const dnnl_status_t status =
      dnnl_sgemm(trans_a, trans_b, m, n, k, 1.0f, a.data_ptr<float>(), lda, b.data_ptr<float>(), ldb, 0.0f, c.data_ptr<float>(), n);
  if (status != dnnl_success) throw LearnError("oneDNN sgemm failed (status " + std::to_string(status) + ")");
}

struct OnednnLinear : torch::autograd::Function<OnednnLinear> {
  // The bias is optional, not an undefined tensor: LibTorch's Function takes no undefined inputs.
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& x, const torch::Tensor& weight,
                               const c10::optional<torch::Tensor>& bias, Activation activation) {
    const torch::Tensor input = x.contiguous(), w = weight.contiguous();
    const c10::optional<torch::Tensor> b = bias ? c10::optional<torch::Tensor>(bias->contiguous()) : c10::nullopt;
    torch::Tensor y = torch::empty({x.size(0), w.size(0)}, x.options());
    if (x.size(0) > 0) {
      try {
        matmul(input, w, b, activation, y);
      } catch (const dnnl::error& e) {
        throw LearnError(std::string("oneDNN matmul failed: ") + e.what());
      }
    }
    // LeakyReLU's gradient follows from its output as well as from its input.
    ctx->save_for_backward({input, w, activation == Activation::leaky_relu ? y : torch::Tensor()});
    ctx->saved_data["bias"] = bias.has_value();
    return y;
  }

  static torch::autograd::tensor_list backward(torch::autograd::AutogradContext* ctx, torch::autograd::tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const torch::Tensor &input = saved[0], &w = saved[1], &activated = saved[2];
    const torch::Tensor g =
        (activated.defined() ? torch::leaky_relu_backward(grads[0], activated, kLeakySlope, true) : grads[0]).contiguous();
    const int64_t rows = input.size(0), in = input.size(1), out = w.size(0);
    torch::Tensor grad_input, grad_weight, grad_bias;
    if (ctx->needs_input_grad(0)) {
      grad_input = torch::empty_like(input);
      if (rows > 0) sgemm('N', 'N', rows, in, out, g, w, grad_input);
    }
    if (ctx->needs_input_grad(1)) {
      grad_weight = rows > 0 ? torch::empty_like(w) : torch::zeros_like(w);
      if (rows > 0) sgemm('T', 'N', out, in, rows, g, input, grad_weight);
    }
    if (ctx->saved_data["bias"].toBool() && ctx->needs_input_grad(2)) grad_bias = g.sum(0);
    return {grad_input, grad_weight, grad_bias, torch::Tensor()};
  }
};

}  // namespace

bool has_onednn_linear() { return true; }

torch::Tensor onednn_linear(const torch::Tensor& x, const torch::Tensor& weight, const torch::Tensor& bias, Activation activation) {
  return OnednnLinear::apply(x, weight, bias.defined() ? c10::optional<torch::Tensor>(bias) : c10::nullopt, activation);
}

#else

bool has_onednn_linear() { return false; }

torch::Tensor onednn_linear(const torch::Tensor&, const torch::Tensor&, const torch::Tensor&, Activation) {
  throw LearnError("this build of auvnet has no oneDNN (libdnnl-dev): onednn_linear() is not available");
}

#endif

torch::Tensor linear(const torch::Tensor& x, const torch::Tensor& weight, const torch::Tensor& bias, Activation activation) {
  // Under autocast the products run in bf16, which LibTorch already sends to oneDNN.
  const bool onednn = has_onednn_linear() && x.device().is_cpu() && x.scalar_type() == torch::kFloat &&
                      weight.scalar_type() == torch::kFloat && x.dim() == 2 && !at::autocast::is_cpu_enabled();
  if (onednn) return onednn_linear(x, weight, bias, activation);
  torch::Tensor y = torch::linear(x, weight, bias);
  // In place over the fresh product: the backward pass then keeps one tensor per layer, not two.
  return activation == Activation::leaky_relu ? torch::leaky_relu_(y, kLeakySlope) : y;
}

torch::Tensor linear(const torch::Tensor& x, torch::nn::LinearImpl& layer, Activation activation) {
  return linear(x, layer.weight, layer.bias, activation);
}

}  // namespace auvnet::learn
