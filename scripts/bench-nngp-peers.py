"""PyTorch's PointNet++ and a GPyTorch GAC-GP layer on the clouds of `spdeshape-bench nngp --write-data DIR`.

The same model as spdeshape's `--model nn-gp --network pointnet2 --layers gac`
(docs/math.md §14.8, docs/benchmarks.md "NN + GP"):
* the clouds come normalized (centred, principal axes, unit RMS radius), as ours sees them;
* single-scale PointNet++: farthest-point sampling of P/2 then P/8 centroids (the first the
  point farthest from the origin), ball queries of the 16 nearest points within 0.4 and 0.8
  (padded with the nearest), shared perceptrons [3, h/2, h] and [3 + h, h, 2h] on local
  coordinates with a maximum per group, a global perceptron [3 + 2h, 2h, F] with its last
  layer linear and the maximum; He-normal weights, zero biases, no batch normalization. The
  groups are computed once per cloud before training, as ours are (the clouds do not change);
* one GP layer of C outputs sharing a GAC kernel (anchors at its inducing points, the kernel of
  scripts/bench-gp-peers.py) on the network's features, zero mean, inducing points by k-means
  of the initial features, lengthscale at their median distance, whitened Cholesky q(u) = N(0, I),
  softmax likelihood without mixing, DeepApproximateMLL of VariationalELBO, float64;
* training as ours: the GP layer alone for the first quarter of the epochs, then both, the
  network by Adam at a tenth of the learning rate.

Prints the torch build's BLAS, the time of each epoch's median, the test accuracy and the final
ELBO per row, in the lines scripts/bench-gp-peers.sh reads.
"""

import argparse
import importlib.util
import math
import pathlib
import time

import numpy as np
import torch
import gpytorch
from gpytorch.likelihoods import SoftmaxLikelihood
from gpytorch.means import ZeroMean
from gpytorch.mlls import DeepApproximateMLL, VariationalELBO
from gpytorch.models.deep_gps import DeepGP

_spec = importlib.util.spec_from_file_location(
    "bench_gp_peers", pathlib.Path(__file__).with_name("bench-gp-peers.py")
)
peers = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(peers)

GROUP = 16
RADII = (0.4, 0.8)


def fps(x, m):
    """Farthest-point sampling, batched: B x N x 3 -> B x m indices."""
    b, n, _ = x.shape
    rows = torch.arange(b)
    idx = torch.zeros(b, m, dtype=torch.long)
    far = x.pow(2).sum(-1).argmax(-1)
    dist = torch.full((b, n), math.inf, dtype=x.dtype)
    for i in range(m):
        idx[:, i] = far
        c = x[rows, far].unsqueeze(1)
        dist = torch.minimum(dist, (x - c).pow(2).sum(-1))
        far = dist.argmax(-1)
    return idx


def ball(x, c, r, k):
    """The k nearest of x (B x N x 3) within r of each centre c (B x M x 3), padded with the
    nearest: B x M x k indices."""
    d = (c.unsqueeze(2) - x.unsqueeze(1)).pow(2).sum(-1)  # exact differences, as ours
    d = torch.where(d <= r * r, d, torch.full_like(d, math.inf))
    val, idx = d.topk(k, dim=-1, largest=False)
    return torch.where(torch.isinf(val), idx[..., :1].expand_as(idx), idx)


def gather(x, idx):
    """x: B x N x C, idx: B x ... -> B x ... x C."""
    b = x.shape[0]
    flat = idx.reshape(b, -1)
    out = torch.gather(x, 1, flat.unsqueeze(-1).expand(-1, -1, x.shape[-1]))
    return out.reshape(*idx.shape, x.shape[-1])


def groups(x, chunk=16):
    """The groups of each cloud, in chunks of clouds (the distances are chunk x M x N x 3)."""
    parts = [groups_of(x[i : i + chunk]) for i in range(0, len(x), chunk)]
    return tuple(torch.cat(t) for t in zip(*parts))


def groups_of(x):
    p = x.shape[1]
    m1, m2 = max(p // 2, 1), max(p // 8, 1)
    c1 = fps(x, m1)
    y = gather(x, c1)
    g1 = ball(x, y, RADII[0], GROUP)
    c2 = fps(y, m2)
    z = gather(y, c2)
    g2 = ball(y, z, RADII[1], GROUP)
    return c1, g1, c2, g2


class Mlp(torch.nn.Module):
    def __init__(self, widths, relu_last=True):
        super().__init__()
        self.layers = torch.nn.ModuleList()
        for a, b in zip(widths, widths[1:]):
            lin = torch.nn.Linear(a, b, dtype=torch.float64)
            torch.nn.init.normal_(lin.weight, std=math.sqrt(2.0 / a))
            torch.nn.init.zeros_(lin.bias)
            self.layers.append(lin)
        self.relu_last = relu_last

    def forward(self, x):
        for i, lin in enumerate(self.layers):
            x = lin(x)
            if self.relu_last or i + 1 < len(self.layers):
                x = torch.relu(x)
        return x


class PointNet2(torch.nn.Module):
    def __init__(self, h, f):
        super().__init__()
        self.sa1 = Mlp([3, max(h // 2, 1), h])
        self.sa2 = Mlp([3 + h, h, 2 * h])
        self.glob = Mlp([3 + 2 * h, 2 * h, f], relu_last=False)

    def forward(self, x, g):
        c1, g1, c2, g2 = g
        y = gather(x, c1)
        f1 = self.sa1(gather(x, g1) - y.unsqueeze(2)).amax(2)
        z = gather(y, c2)
        local = gather(y, g2) - z.unsqueeze(2)
        f2 = self.sa2(torch.cat([local, gather(f1, g2)], -1)).amax(2)
        return self.glob(torch.cat([z, f2], -1)).amax(1)


class NnGp(DeepGP):
    def __init__(self, net, layer, classes):
        super().__init__()
        self.net, self.layer = net, layer
        self.likelihood = SoftmaxLikelihood(num_features=classes, num_classes=classes, mixing_weights=False)

    def forward(self, x, g):
        return self.layer(self.net(x, g))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("data")
    ap.add_argument("--epochs", type=int, default=40)
    ap.add_argument("--batch-size", type=int, default=32)
    ap.add_argument("--inducing", type=int, default=32)
    ap.add_argument("--hidden", type=int, default=32)
    ap.add_argument("--net-features", type=int, default=16)
    ap.add_argument("--samples", type=int, default=10, help="likelihood samples")
    ap.add_argument("--lr", type=float, default=0.01)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    if a.threads:
        torch.set_num_threads(a.threads)
    torch.manual_seed(a.seed)
    rng = np.random.default_rng(a.seed)
    load = lambda n: (np.load(f"{a.data}/x_{n}.npy"), np.loadtxt(f"{a.data}/y_{n}.txt", dtype=int))
    (x, y), (xt, yt) = load("train"), load("test")
    classes = int(y.max()) + 1
    xs = torch.as_tensor(x).reshape(len(x), -1, 3)
    xts = torch.as_tensor(xt).reshape(len(xt), -1, 3)
    print(
        f"gpytorch {gpytorch.__version__}, torch {torch.__version__}, {torch.get_num_threads()} threads; "
        f"{peers.blas_info()}"
    )
    t0 = time.perf_counter()
    g, gt = groups(xs), groups(xts)
    print(f"groups of {len(x) + len(xt)} clouds of {xs.shape[1]} points: {time.perf_counter() - t0:.2f} s")
    net = PointNet2(a.hidden, a.net_features).double()
    with torch.no_grad():
        f0 = net(xs, g).numpy()
    z = peers.kmeans(f0, min(a.inducing, len(f0)), rng)
    layer = peers.Layer(
        z, classes, "gac", ZeroMean(batch_shape=torch.Size([classes])), 1.0, peers.median_distance(f0)
    )
    model = NnGp(net, layer, classes).double()
    mll = DeepApproximateMLL(VariationalELBO(model.likelihood, model, num_data=len(x)))
    net_params = set(id(p) for p in net.parameters())
    gp_params = [p for p in model.parameters() if id(p) not in net_params]
    opt_gp = torch.optim.Adam(gp_params, lr=a.lr)
    opt_net = torch.optim.Adam(net.parameters(), lr=0.1 * a.lr)
    ys = torch.as_tensor(y)
    warmup = a.epochs // 4
    times, elbo = [], float("nan")
    for epoch in range(a.epochs):
        t0 = time.perf_counter()
        perm = torch.randperm(len(xs))
        total = 0.0
        for b in range(0, len(xs), a.batch_size):
            idx = perm[b : b + a.batch_size]
            gb = tuple(t[idx] for t in g)
            with gpytorch.settings.num_likelihood_samples(a.samples):
                opt_gp.zero_grad()
                opt_net.zero_grad()
                loss = -mll(model(xs[idx], gb), ys[idx])
                loss.backward()
                opt_gp.step()
                if epoch >= warmup:
                    opt_net.step()
            total += -loss.item() * len(idx) / len(xs)
        times.append(time.perf_counter() - t0)
        elbo = total
    peers.evaluate(model, lambda: model(xts, gt), yt, classes, times, elbo)


if __name__ == "__main__":
    main()
