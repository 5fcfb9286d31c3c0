#!/usr/bin/python3
"""The three products of one MLP layer (forward y = x W^T, input gradient g W, weight gradient
g^T x) at the reference step's shapes, by each route LibTorch offers on a CPU, side by side in
one run: torch.mm (the system BLAS), a 1x1 convolution over a channels-last view (oneDNN's
convolution and its backward, what lib/learn's linear() used before) and oneDNN's sgemm (what
it calls for the two gradients; its forward is a oneDNN matmul with the bias and LeakyReLU
fused, measured at the step level by train_step). Prints GFLOP/s, medians of several repeats.

  linear_routes.py [--threads 2] [--rows 16384] [--repeats 5]

Set OPENBLAS_CORETYPE (e.g. SkylakeX) on CPUs that Debian's OpenBLAS 0.3.21 takes for a
Prescott, or the torch.mm column measures the misdetection rather than the BLAS.
"""
import argparse

import torch

from compare_step import gflops, onednn_sgemm, openblas_core

# (inputs, outputs) of the step's layers, most FLOPs first (lib/learn model_options.h defaults).
SHAPES = [(1024, 1024), (1026, 1024), (512, 512), (1024, 128), (1024, 64)]


def routes(rows, inputs, outputs):
    """{route: {product: callable}} for one layer's three products."""
    x, w, g = torch.randn(rows, inputs), torch.randn(outputs, inputs), torch.randn(rows, outputs)
    image = x.view(1, rows, 1, inputs).permute(0, 3, 1, 2)   # [1, in, P, 1] channels-last, no copy
    upstream = g.view(1, rows, 1, outputs).permute(0, 3, 1, 2)
    kernel = w.view(outputs, inputs, 1, 1)

    def convolution_backward(mask):
        return lambda: torch.ops.aten.convolution_backward(upstream, image, kernel, None, [1, 1], [0, 0], [1, 1], False,
                                                           [0, 0], 1, mask)

    y, gx, gw = torch.empty(rows, outputs), torch.empty(rows, inputs), torch.empty(outputs, inputs)
    return {
        "torch.mm": {"forward": lambda: x.mm(w.t()), "input grad": lambda: g.mm(w), "weight grad": lambda: g.t().mm(x)},
        "conv1x1": {"forward": lambda: torch.conv2d(image, kernel), "input grad": convolution_backward([True, False, False]),
                    "weight grad": convolution_backward([False, True, False])},
        # The calls linear() makes (lib/learn/src/linear.cpp), transposes included.
        "onednn sgemm": {"forward": onednn_sgemm(x, w, y, transpose_b=True), "input grad": onednn_sgemm(g, w, gx),
                         "weight grad": onednn_sgemm(g, x, gw, transpose_a=True)},
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--rows", type=int, default=16384)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    torch.set_num_threads(args.threads)  # OpenMP's thread count, which oneDNN's sgemm reads too
    print(f"{args.rows} rows, {args.threads} threads, OpenBLAS core {openblas_core()}; GFLOP/s, median of {args.repeats}")
    print(f"{'layer':>11s} {'route':>13s} {'forward':>8s} {'input grad':>11s} {'weight grad':>12s}")
    for inputs, outputs in SHAPES:
        flops = 2 * args.rows * inputs * outputs
        for name, products in routes(args.rows, inputs, outputs).items():
            if None in products.values():
                print(f"{inputs:5d}->{outputs:<5d} {name:>13s} not available (no libdnnl)")
                continue
            speeds = [gflops(products[p], flops, args.repeats) for p in ("forward", "input grad", "weight grad")]
            print(f"{inputs:5d}->{outputs:<5d} {name:>13s} {speeds[0]:8.0f} {speeds[1]:11.0f} {speeds[2]:12.0f}", flush=True)


if __name__ == "__main__":
    main()
