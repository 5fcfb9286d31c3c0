#!/usr/bin/python3
"""The training-step comparison of issue 8, in one invocation: the machine's matrix-product peak
(fp32 and bf16, LibTorch's own kernels through Debian's python3-torch, which shares libtorch1.13
with the project), then the project's step (bench/train_step) and the plain PyTorch step
(bench/pytorch_step.py) one after the other, alternating, for several rounds, at the same thread
count; prints per-round and median figures, the ratios, the step's analytic FLOPs and the
achieved fraction of the measured peak, and each program's peak resident memory.

  compare_step.py [--train-step build/bench/train_step] [--threads 2] [--rounds 3] [--steps 10]
                  [--warmup 2] [--precisions fp32,bf16]

Debian's OpenBLAS 0.3.21 takes some recent Xeons for a Prescott (SSE3) unless OPENBLAS_CORETYPE is
set, which makes plain PyTorch's fp32 products several times slower than they can be; the core
OpenBLAS chose is printed first, so that an unfair baseline shows (run with, for example,
OPENBLAS_CORETYPE=SkylakeX on such a machine).
"""
import argparse
import ctypes
import ctypes.util
import os
import re
import statistics
import subprocess
import sys
import time

import torch

HERE = os.path.dirname(os.path.abspath(__file__))

# The reference sizes (lib/learn model_options.h and batch.h defaults, as in both step programs).
P = 16384
VOXELS, ENCODER = 64, [32, 64, 128, 256]
FEATURES, CODE = 512, 256
UV, UV_LAYERS = 1024, 3
MASKER, MASKER_LAYERS = 512, 3
GENERATORS = [(1024, 64), (128, 16)]


def linear(rows, inputs, outputs, input_grad=True):
    """Forward, weight-gradient and (when the input needs one) input-gradient products."""
    one = 2 * rows * inputs * outputs
    return one * (3 if input_grad else 2)


def mlp(features, hidden, layers, out):
    # The first layer's input is data (points, normals): no gradient to it.
    return linear(P, features, hidden, False) + (layers - 1) * linear(P, hidden, hidden) + linear(P, hidden, out)


def generator(width, bases):
    return (linear(P, 2, width) + 3 * linear(P, width + 2, width) + 2 * linear(P, width, width) +
            linear(P, width, bases) + linear(P, bases, 9))


def encoder():
    flops, channels, side = 0, 5, VOXELS
    for i, out in enumerate(ENCODER):
        side //= 2
        flops += linear(side ** 3, channels * 64, out, input_grad=i > 0)  # 4^3 kernel, stride 2
        channels = out
    flops += linear(1, channels * side ** 3, FEATURES)
    flops += linear(1, FEATURES, CODE) + linear(1, FEATURES, sum(b * 9 for _, b in GENERATORS))
    return flops


def step_flops():
    """Multiply-adds x 2 of every product and convolution of a step, forward and backward.
    Elementwise work (activations, losses, Adam) is left out: it is not what a peak measures."""
    parts = dict(encoder=encoder(), uv_mapper=mlp(3, UV, UV_LAYERS, 2), masker=mlp(6, MASKER, MASKER_LAYERS, 1))
    for k, (w, b) in enumerate(GENERATORS):
        parts[f"generator{k}"] = generator(w, b)
    return parts


def onednn_sgemm(a, b, c, transpose_a=False, transpose_b=False):
    """A callable for c = op(a) op(b) through oneDNN's sgemm (libdnnl, the library LibTorch loads),
    the call lib/learn's linear() makes for its fp32 gradients; all three contiguous row-major matrices, op
    transposing where asked. None when oneDNN is not there."""
    name = ctypes.util.find_library("dnnl")
    if not name:
        return None
    sgemm = ctypes.CDLL(name).dnnl_sgemm
    i64, f32, ptr = ctypes.c_int64, ctypes.c_float, ctypes.c_void_p
    sgemm.argtypes = [ctypes.c_char, ctypes.c_char, i64, i64, i64, f32, ptr, i64, ptr, i64, f32, ptr, i64]
    m, n = c.shape
    k = a.size(0) if transpose_a else a.size(1)
    flag = {False: b"N", True: b"T"}
    return lambda: sgemm(flag[transpose_a], flag[transpose_b], m, n, k, 1.0, a.data_ptr(), a.size(1), b.data_ptr(),
                         b.size(1), 0.0, c.data_ptr(), n)


def matmul_peak(dtype, threads, size=2048, repeats=5):
    """GFLOP/s of a size^3 product by each of LibTorch's routes, {route: GFLOP/s}: torch.mm (the
    system BLAS for fp32, oneDNN for bf16), the same product as a 1x1 convolution over a
    channels-last view (oneDNN) and, for fp32, oneDNN's sgemm (lib/learn's linear() gradients)."""
    torch.set_num_threads(threads)  # OpenMP's thread count, which oneDNN's sgemm reads too
    a = torch.randn(size, size).to(dtype)
    b = torch.randn(size, size).to(dtype)
    kernel = b.t().reshape(size, size, 1, 1)
    image = a.view(1, size, 1, size).permute(0, 3, 1, 2)
    routes = {"mm": lambda: a.mm(b), "conv1x1": lambda: torch.nn.functional.conv2d(image, kernel)}
    sgemm = onednn_sgemm(a, b, torch.empty(size, size)) if dtype == torch.float32 else None
    if sgemm:
        routes["onednn-sgemm"] = sgemm
    return {name: gflops(product, 2 * size ** 3, repeats) for name, product in routes.items()}


def gflops(product, flops, repeats):
    """GFLOP/s of a callable that does flops, the median of repeats calls after one warm-up."""
    product()
    times = []
    for _ in range(repeats):
        began = time.perf_counter()
        product()
        times.append(time.perf_counter() - began)
    return flops / statistics.median(times) / 1e9


def run(command):
    """Runs one step program; returns (median s, peak RSS MiB, last loss, its output)."""
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"compare_step: {' '.join(command)} failed ({result.returncode}):\n{result.stdout}{result.stderr}")
    found = re.search(r"median ([0-9.]+) s per step.*last loss ([-0-9.naif]+), peak RSS ([0-9]+) MiB", result.stdout)
    if not found:
        sys.exit(f"compare_step: cannot read the figures of {' '.join(command)}:\n{result.stdout}")
    return float(found.group(1)), float(found.group(3)), float(found.group(2)), result.stdout.strip()


def openblas_core():
    """The kernel set OpenBLAS chose in this process (the system BLAS behind torch.mm), or why not known."""
    name = ctypes.util.find_library("openblas")
    if not name:
        return "no OpenBLAS found"
    corename = ctypes.CDLL(name).openblas_get_corename
    corename.restype = ctypes.c_char_p
    return corename().decode()


def load():
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--train-step", default=os.path.join(HERE, "..", "build", "bench", "train_step"))
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--steps", type=int, default=10)
    parser.add_argument("--warmup", type=int, default=2)
    parser.add_argument("--precisions", default="fp32,bf16")
    args = parser.parse_args()
    precisions = args.precisions.split(",")
    common = ["--threads", str(args.threads), "--steps", str(args.steps), "--warmup", str(args.warmup)]

    print(f"load average at start: {load()}; OpenBLAS core: {openblas_core()} "
          f"(OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', 'unset')})", flush=True)
    routes = {"fp32": matmul_peak(torch.float32, args.threads), "bf16": matmul_peak(torch.bfloat16, args.threads)}
    print(f"matmul peak, {args.threads} threads, 2048^3 (GFLOP/s): " + "; ".join(
        f"{p} " + ", ".join(f"{name} {v:.0f}" for name, v in r.items()) for p, r in routes.items()))
    peak = {p: max(r.values()) for p, r in routes.items()}  # the machine's peak: its fastest route
    parts = step_flops()
    flops = sum(parts.values())
    print("step FLOPs (products and convolutions, forward + backward): " +
          ", ".join(f"{k} {v / 1e9:.1f}" for k, v in parts.items()) + f"; total {flops / 1e9:.1f} GFLOP")

    seconds = {(who, p): [] for who in ("auvnet", "pytorch") for p in precisions}
    memory = {}
    for r in range(args.rounds):
        for p in precisions:
            for who in ("auvnet", "pytorch") if r % 2 == 0 else ("pytorch", "auvnet"):
                command = ([args.train_step] if who == "auvnet" else [sys.executable, os.path.join(HERE, "pytorch_step.py")])
                s, rss, loss, _ = run(command + common + ["--precision", p])
                seconds[(who, p)].append(s)
                memory[(who, p)] = max(memory.get((who, p), 0), rss)
                print(f"round {r + 1} {p:4s} {who:7s} {s:7.3f} s/step  loss {loss:.6f}  peak RSS {rss:5.0f} MiB  "
                      f"load {load()}", flush=True)

    print(f"\nmedians over {args.rounds} rounds of {args.steps} steps ({args.warmup} warm-up), {args.threads} threads:")
    for p in precisions:
        ours, theirs = statistics.median(seconds[("auvnet", p)]), statistics.median(seconds[("pytorch", p)])
        ratios = [t / o for o, t in zip(seconds[("auvnet", p)], seconds[("pytorch", p)])]
        achieved = flops / ours / 1e9
        fractions = [f"{100 * achieved / peak[q]:.0f}% of the {q} peak" for q in dict.fromkeys([p, "fp32"])]
        print(f"  {p}: auvnet {ours:.3f} s, pytorch {theirs:.3f} s, pytorch/auvnet {theirs / ours:.2f}x "
              f"(per round {', '.join(f'{x:.2f}' for x in ratios)}); auvnet {achieved:.0f} GFLOP/s = "
              f"{', '.join(fractions)}; "
              f"peak RSS auvnet {memory[('auvnet', p)]:.0f} MiB, pytorch {memory[('pytorch', p)]:.0f} MiB")
    if "fp32" in precisions and "bf16" in precisions:
        for who in ("auvnet", "pytorch"):
            f32, b16 = statistics.median(seconds[(who, "fp32")]), statistics.median(seconds[(who, "bf16")])
            print(f"  {who} bf16 speed-up over fp32: {f32 / b16:.2f}x")
    print(f"load average at end: {load()}")


if __name__ == "__main__":
    main()
