#!/usr/bin/python3
"""Seconds per training step of a plain PyTorch AUV-Net at the reference sizes, for comparison with
the project's LibTorch trainer (bench/train_step.cpp). Same model, losses, weights, optimiser and
input shape as train_step; written the way a PyTorch user would (nn.Linear on concatenated inputs,
autograd, torch.optim.Adam) with the reference's dense smoothness: the M x N distance matrices of
the batch in 3D and in UV, thresholded at sigma = 0.02.

  pytorch_step.py [--threads T] [--steps S] [--warmup W] [--precision fp32|bf16]

bf16 runs the step under torch.autocast("cpu", torch.bfloat16). Prints the median seconds per step
and the process's peak resident memory.
"""
import argparse
import math
import resource
import statistics
import sys
import time

import torch
from torch import nn

# The reference sizes (lib/learn model_options.h defaults, batch.h defaults).
VOXELS = 64
ENCODER_CHANNELS = [32, 64, 128, 256]
ENCODER_FEATURES = 512
SHAPE_CODE = 256
UV_WIDTH, UV_LAYERS = 1024, 3
MASKER_WIDTH, MASKER_LAYERS = 512, 3
GENERATORS = [(1024, 64), (128, 16)]  # (width, bases)
POINTS, ANCHORS = 16384, 2048
SIGMA = 0.02
WEIGHTS = dict(color=1.0, normal=0.1, xyz=10.0, smooth=10.0, prior=1.0)  # stage 1 of the car schedule
LEARNING_RATE = 2e-5


def leaky(x):
    return nn.functional.leaky_relu(x, 0.02)


class Encoder(nn.Module):
    def __init__(self):
        super().__init__()
        layers, c = [], 5
        for out in ENCODER_CHANNELS:
            layers += [nn.Conv3d(c, out, 4, stride=2, padding=1, bias=False), nn.InstanceNorm3d(out), nn.LeakyReLU(0.02)]
            c = out
        remaining = VOXELS >> len(ENCODER_CHANNELS)
        layers += [nn.Conv3d(c, ENCODER_FEATURES, remaining), nn.LeakyReLU(0.02)]
        self.body = nn.Sequential(*layers)
        self.code_head = nn.Conv3d(ENCODER_FEATURES, SHAPE_CODE, 1)
        self.coefficient_head = nn.Conv3d(ENCODER_FEATURES, sum(b * 9 for _, b in GENERATORS), 1)

    def forward(self, voxels):
        f = self.body(voxels)
        return torch.sigmoid(self.code_head(f)).reshape(-1), self.coefficient_head(f).reshape(-1)


class ConditionedMlp(nn.Module):
    def __init__(self, point_features, hidden, layers, out):
        super().__init__()
        self.point_in = nn.Linear(point_features, hidden)
        self.code_in = nn.Linear(SHAPE_CODE, hidden, bias=False)
        self.hidden = nn.ModuleList([nn.Linear(hidden, hidden) for _ in range(layers - 1)])
        self.out = nn.Linear(hidden, out)

    def forward(self, points, z):
        x = leaky(self.point_in(points) + self.code_in(z.reshape(1, -1)))
        for layer in self.hidden:
            x = leaky(layer(x))
        return self.out(x)


class Generator(nn.Module):
    def __init__(self, width, bases):
        super().__init__()
        self.bases = bases
        sizes = [2] + [width + 2] * 3 + [width] * 2
        self.layers = nn.ModuleList([nn.Linear(s, width) for s in sizes] + [nn.Linear(width, bases)])

    def forward(self, uv, coefficients):
        x = uv
        for l, layer in enumerate(self.layers):
            if 1 <= l <= 3:
                x = torch.cat([x, uv], 1)
            x = layer(x)
            if l + 1 < len(self.layers):
                x = leaky(x)
        return torch.sigmoid(x @ coefficients.reshape(self.bases, 9))


class AuvNet(nn.Module):
    def __init__(self):
        super().__init__()
        self.encoder = Encoder()
        self.uv_mapper = ConditionedMlp(3, UV_WIDTH, UV_LAYERS, 2)
        self.masker = ConditionedMlp(6, MASKER_WIDTH, MASKER_LAYERS, 1)
        self.generators = nn.ModuleList([Generator(w, b) for w, b in GENERATORS])
        with torch.no_grad():
            self.masker.out.bias.zero_()

    def forward(self, voxels, points, normals):
        z, coefficients = self.encoder(voxels.unsqueeze(0))
        uv = self.uv_mapper(points, z)
        m = torch.sigmoid(self.masker(torch.cat([points, normals], 1), z))
        masks = torch.cat([m, 1 - m], 1)
        channels, offset = [], 0
        for g in self.generators:
            channels.append(g(uv, coefficients[offset:offset + g.bases * 9]))
            offset += g.bases * 9
        return uv, masks, channels


def grid_sphere(rows=256, cols=128):
    """The shape of train_step: a sphere of radius 0.45 on a latitude-longitude grid."""
    theta = (torch.arange(rows, dtype=torch.float32) + 0.5) / rows * math.pi
    phi = torch.arange(cols, dtype=torch.float32) / cols * 2 * math.pi
    t, p = torch.meshgrid(theta, phi, indexing="ij")
    normals = torch.stack([t.sin() * p.cos(), t.cos(), t.sin() * p.sin()], 2).reshape(-1, 3)
    points = 0.45 * normals
    front = (normals[:, 1] > -0.5).float()
    voxels = torch.zeros(5, VOXELS, VOXELS, VOXELS)
    cell = ((points + 0.5) * VOXELS).floor().long()
    voxels[0, cell[:, 0], cell[:, 1], cell[:, 2]] = 1.0
    return dict(points=points, normals=normals, colors=(normals + 1) / 2, voxels=voxels,
                prior_masks=torch.stack([front, 1 - front], 1), prior_uv=points[:, [0, 2]].contiguous())


def masked_mse(channels, masks, first, truth):
    return sum(masks[:, k] * (c[:, first:first + 3] - truth).pow(2).mean(1) for k, c in enumerate(channels)).mean()


def dense_smoothness(points, uv):
    """(1 / MN) sum_i<M sum_j<N |D(p_i, p_j) - D(q_i, q_j)| T(p_i, p_j), the full matrices."""
    d_p = torch.cdist(points[:ANCHORS], points)
    d_q = torch.cdist(uv[:ANCHORS], uv)
    near = (d_p < SIGMA).to(d_p.dtype)
    return ((d_p - d_q).abs() * near).mean()


def train_step(model, optimizer, shape, generator, precision):
    """One Adam step on a contiguous slice of N points; returns the weighted total before the step."""
    start = int(torch.randint(0, shape["points"].shape[0] - POINTS + 1, (1,), generator=generator))
    b = {k: v[start:start + POINTS] for k, v in shape.items() if k != "voxels"}
    optimizer.zero_grad()
    with torch.autocast("cpu", dtype=torch.bfloat16, enabled=precision == "bf16"):
        uv, predicted, channels = model(shape["voxels"], b["points"], b["normals"])
    uv, predicted, channels = uv.float(), predicted.float(), [c.float() for c in channels]
    masks = b["prior_masks"]  # the prior is active: its mask stands in for the predicted one
    terms = dict(color=masked_mse(channels, masks, 0, b["colors"]),
                 normal=masked_mse(channels, masks, 3, (b["normals"] + 1) / 2),
                 xyz=masked_mse(channels, masks, 6, b["points"] + 0.5),
                 smooth=dense_smoothness(b["points"], uv),
                 prior=((predicted[:, 0] - masks[:, 0]).pow(2) + (uv - b["prior_uv"]).pow(2).sum(1)).mean())
    total = sum(WEIGHTS[k] * v for k, v in terms.items())
    total.backward()
    optimizer.step()
    return float(total)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--steps", type=int, default=10)
    parser.add_argument("--warmup", type=int, default=2)
    parser.add_argument("--precision", choices=["fp32", "bf16"], default="fp32")
    args = parser.parse_args()
    if args.threads > 0:
        torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    model = AuvNet()
    optimizer = torch.optim.Adam(model.parameters(), lr=LEARNING_RATE)
    shape = grid_sphere()
    batches = torch.Generator().manual_seed(0)
    print(f"pytorch {torch.__version__}, {torch.get_num_threads()} threads, precision {args.precision}, "
          f"N = {POINTS} points, M = {ANCHORS} anchors, dense smoothness")
    seconds = []
    for s in range(args.warmup + args.steps):
        began = time.perf_counter()
        total = train_step(model, optimizer, shape, batches, args.precision)
        if s >= args.warmup:
            seconds.append(time.perf_counter() - began)
        if not math.isfinite(total):
            sys.exit(f"pytorch_step: step {s} gave a non-finite loss {total}")
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"median {statistics.median(seconds):.3f} s per step over {args.steps} steps "
          f"(min {min(seconds):.3f}, max {max(seconds):.3f}), last loss {total:.6f}, peak RSS {peak:.0f} MiB")


if __name__ == "__main__":
    main()
