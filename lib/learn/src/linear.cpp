#include "auvnet/learn/linear.h"

#include <ATen/autocast_mode.h>

#include <string>

#include "auvnet/learn/error.h"

#ifdef AUVNET_HAVE_ONEDNN
#include <oneapi/dnnl/dnnl.h>
#endif

namespace auvnet::learn {

#ifdef AUVNET_HAVE_ONEDNN

namespace {

// C [m, n] = op(A) op(B) + beta C, all row-major and contiguous. oneDNN takes its thread count
// from OpenMP, as LibTorch's own kernels do (torch::set_num_threads sets it).
void sgemm(char trans_a, char trans_b, int64_t m, int64_t n, int64_t k, const torch::Tensor& a, const torch::Tensor& b, float beta,
           torch::Tensor& c) {
  const int64_t lda = trans_a == 'N' ? k : m, ldb = trans_b == 'N' ? n : k;
  const dnnl_status_t status = dnnl_sgemm(trans_a, trans_b, m, n, k, 1.0f, a.data_ptr<float>(), lda, b.data_ptr<float>(), ldb, beta,
                                          c.data_ptr<float>(), n);
  if (status != dnnl_success) throw LearnError("oneDNN sgemm failed (status " + std::to_string(status) + ")");
}

// The product with its two gradient products, each one sgemm; the bias is added by starting
// the output from it (beta = 1) and its gradient is a column sum.
struct SgemmLinear : torch::autograd::Function<SgemmLinear> {
  // The bias is optional, not an undefined tensor: LibTorch's Function takes no undefined inputs.
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& x, const torch::Tensor& weight,
                               const c10::optional<torch::Tensor>& bias) {
    const int64_t rows = x.size(0), in = x.size(1), out = weight.size(0);
    const torch::Tensor input = x.contiguous(), w = weight.contiguous();
    ctx->save_for_backward({input, w});
    ctx->saved_data["bias"] = bias.has_value();
    torch::Tensor y = torch::empty({rows, out}, x.options());
    if (bias) y.copy_(*bias);  // broadcast over the rows: sgemm adds the product to it
    if (rows > 0) sgemm('N', 'T', rows, out, in, input, w, bias ? 1.0f : 0.0f, y);
    return y;
  }

  static torch::autograd::tensor_list backward(torch::autograd::AutogradContext* ctx, torch::autograd::tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const torch::Tensor &input = saved[0], &w = saved[1], g = grads[0].contiguous();
    const int64_t rows = input.size(0), in = input.size(1), out = w.size(0);
    torch::Tensor grad_input, grad_weight, grad_bias;
    if (ctx->needs_input_grad(0)) {
      grad_input = torch::empty_like(input);
      if (rows > 0) sgemm('N', 'N', rows, in, out, g, w, 0.0f, grad_input);
    }
    if (ctx->needs_input_grad(1)) {
      grad_weight = rows > 0 ? torch::empty_like(w) : torch::zeros_like(w);
      if (rows > 0) sgemm('T', 'N', out, in, rows, g, input, 0.0f, grad_weight);
    }
    if (ctx->saved_data["bias"].toBool() && ctx->needs_input_grad(2)) grad_bias = g.sum(0);
    return {grad_input, grad_weight, grad_bias};
  }
};

}  // namespace

bool has_onednn_linear() { return true; }

torch::Tensor onednn_linear(const torch::Tensor& x, const torch::Tensor& weight, const torch::Tensor& bias) {
  return bias.defined() ? SgemmLinear::apply(x, weight, c10::optional<torch::Tensor>(bias))
                        : SgemmLinear::apply(x, weight, c10::optional<torch::Tensor>());
}

#else

bool has_onednn_linear() { return false; }

torch::Tensor onednn_linear(const torch::Tensor&, const torch::Tensor&, const torch::Tensor&) {
  throw LearnError("this build of auvnet has no oneDNN (libdnnl-dev): onednn_linear() is not available");
}

#endif

torch::Tensor linear(const torch::Tensor& x, torch::nn::LinearImpl& layer) {
  // Under autocast the products run in bf16, which LibTorch already sends to oneDNN.
  const bool sgemm_route = has_onednn_linear() && x.device().is_cpu() && x.scalar_type() == torch::kFloat &&
                           layer.weight.scalar_type() == torch::kFloat && x.dim() == 2 && !at::autocast::is_cpu_enabled();
  return sgemm_route ? onednn_linear(x, layer.weight, layer.bias) : layer.forward(x);
}

}  // namespace auvnet::learn
