"""GPyTorch's deep GP on the data of `spdeshape-bench gp --write-data DIR`.

The same model as spdeshape's `gac:10,rbf` (docs/benchmarks.md, "Deep GPs"): a hidden layer of
10 GPs sharing one GAC kernel (docs/math.md §14.2, anchors at the layer's inducing points) and a fixed
linear mean (the top 10 right singular vectors of the standardized training inputs, sign-fixed),
then a last layer of 4 GPs sharing one ARD RBF kernel with zero mean; 64 inducing points per
layer initialized by k-means (Lloyd from random training rows), whitened Cholesky variational
distributions (hidden 1e-5 I, last I), softmax likelihood without mixing, DeepApproximateMLL of
VariationalELBO, Adam, float64. The settings of GPyTorch's DeepGP example: batch
1024, lr 0.01, 10 likelihood samples, which a GPyTorch deep GP also uses as the samples through
the layers.

Prints the time of each epoch, the median, the test accuracy and the final ELBO per row.
"""

import argparse
import math
import re
import time

import numpy as np
import torch
import gpytorch
from gpytorch.distributions import MultivariateNormal
from gpytorch.kernels import Kernel, RBFKernel, ScaleKernel
from gpytorch.likelihoods import SoftmaxLikelihood
from gpytorch.means import Mean, ZeroMean
from gpytorch.mlls import DeepApproximateMLL, VariationalELBO
from gpytorch.models.deep_gps import DeepGP, DeepGPLayer
from gpytorch.variational import CholeskyVariationalDistribution, VariationalStrategy


def blas_info():
    """Which BLAS each library of the peer runs: torch's own build (MKL in the PyPI wheel) and
    numpy's (the OpenBLAS its wheel bundles); neither loads the system's libblas.so.3."""
    torch_blas = ", ".join(re.findall(r"(?:BLAS|LAPACK)_INFO=\w+", torch.__config__.show())) or "not reported"
    try:
        b = np.show_config(mode="dicts")["Build Dependencies"]["blas"]
        numpy_blas = f"{b.get('name')} {b.get('version', '')}".strip()
    except Exception:  # an older numpy without mode="dicts"
        numpy_blas = "not reported"
    return f"torch BLAS: {torch_blas}; numpy BLAS: {numpy_blas}"


def sq_dist(x, c):
    return (x.pow(2).sum(-1, keepdim=True) + c.pow(2).sum(-1) - 2 * x @ c.transpose(-1, -2)).clamp_min(0)


class GAC(Kernel):
    """K(x, x') = sum_m T(x, c_m) W_m T(c_m, x'), T = (1/4pi) sum_n e^{-k_n rho} cos(k_n rho + a_n),
    rho = |x - c| / l, W_m = sum_m' |T(c_m, c_m')|; the anchors c are the layer's inducing points."""

    has_lengthscale = True

    def __init__(self, anchors, **kw):
        super().__init__(**kw)
        self.anchors = anchors
        n = torch.arange(1, 11, dtype=torch.float64)
        k0 = torch.sqrt(0.2 * math.pi * n)
        self.register_parameter("raw_k", torch.nn.Parameter(k0 + torch.log(-torch.expm1(-k0))))
        self.register_parameter("alpha", torch.nn.Parameter(torch.linspace(0, math.pi / 2, 10, dtype=torch.float64)))

    def base(self, x, c):
        rho = sq_dist(x, c).clamp_min(1e-30).sqrt() / self.lengthscale.squeeze()
        k = torch.nn.functional.softplus(self.raw_k)
        a = self.alpha.clamp(0, math.pi / 2)
        t = 0
        for i in range(10):  # term by term: the full tensor would be 10x the memory
            t = t + torch.exp(-k[i] * rho) * torch.cos(k[i] * rho + a[i])
        return t / (4 * math.pi)

    def forward(self, x1, x2, diag=False, **params):
        c = self.anchors()
        w = self.base(c, c).abs().sum(-1)
        f1 = self.base(x1, c) * w.sqrt()
        if diag:
            return f1.pow(2).sum(-1)
        f2 = self.base(x2, c) * w.sqrt()
        return f1 @ f2.transpose(-1, -2)


class FixedLinearMean(Mean):
    def __init__(self, p):  # p: d_in x d_out
        super().__init__()
        self.register_buffer("weights", torch.as_tensor(p.T.copy()).unsqueeze(-1))  # d_out x d_in x 1

    def forward(self, x):
        return x.matmul(self.weights).squeeze(-1)


class Layer(DeepGPLayer):
    def __init__(self, z, d_out, kernel, mean, q_scale, ell):
        m, d_in = z.shape
        dist = CholeskyVariationalDistribution(m, batch_shape=torch.Size([d_out]))
        strat = VariationalStrategy(self, torch.as_tensor(z), dist, learn_inducing_locations=True)
        super().__init__(strat, d_in, d_out)
        with torch.no_grad():
            dist.variational_mean.zero_()
            dist.chol_variational_covar.copy_(q_scale * torch.eye(m, dtype=torch.float64).expand(d_out, m, m))
            # Keep this start: otherwise the strategy resets q to the prior on its first call.
            strat.variational_params_initialized.fill_(1)
        if kernel == "gac":
            base = GAC(lambda: self.variational_strategy.inducing_points)
        else:
            base = RBFKernel(ard_num_dims=d_in)
        self.covar_module = ScaleKernel(base)
        self.covar_module.outputscale = 1.0
        base.lengthscale = ell
        self.mean_module = mean

    def forward(self, x):
        return MultivariateNormal(self.mean_module(x), self.covar_module(x))


class Model(DeepGP):
    def __init__(self, hidden, last, classes):
        super().__init__()
        self.hidden, self.last = hidden, last
        self.likelihood = SoftmaxLikelihood(num_features=classes, num_classes=classes, mixing_weights=False)

    def forward(self, x):
        return self.last(self.hidden(x))


def kmeans(x, m, rng):
    c = x[rng.choice(len(x), m, replace=False)].copy()
    assign = None
    for _ in range(100):
        d = ((x[:, None, :] - c[None]) ** 2).sum(-1)
        a = d.argmin(1)
        if assign is not None and (a == assign).all():
            break
        assign = a
        for j in range(m):
            if (a == j).any():
                c[j] = x[a == j].mean(0)
    return c


def median_distance(x):
    x = x[:2000]
    d = np.sqrt(np.maximum(((x[:, None, :] - x[None]) ** 2).sum(-1), 0))
    return float(np.median(d[np.triu_indices(len(x), 1)]))


def evaluate(model, forward, yt, classes, times, elbo):
    """Test accuracy of `forward()` (the model on the test rows, 100 likelihood samples) and
    the lines scripts/bench-gp-peers.sh reads: time per epoch, accuracy, final ELBO."""
    t0 = time.perf_counter()
    model.eval()
    with torch.no_grad(), gpytorch.settings.num_likelihood_samples(100):
        probs = model.likelihood(forward()).probs
        probs = probs.reshape(-1, len(yt), classes).mean(0)
    acc = float((probs.argmax(-1).numpy() == yt).mean())
    pred = time.perf_counter() - t0
    st = sorted(times)
    print(
        f"time per epoch: median {st[len(st) // 2]:.3f} s (first {times[0]:.3f} s, min {st[0]:.3f}, max {st[-1]:.3f}); "
        f"training {sum(times):.1f} s; prediction of {len(yt)} rows (100 samples) {pred:.2f} s"
    )
    print(f"test accuracy {acc:.4f} (chance {1 / classes:.2f}); final ELBO per row {elbo:.4f}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("data")
    ap.add_argument("--epochs", type=int, default=100)
    ap.add_argument("--batch-size", type=int, default=1024)
    ap.add_argument("--inducing", type=int, default=64)
    ap.add_argument("--hidden", type=int, default=10)
    ap.add_argument("--samples", type=int, default=10)
    ap.add_argument("--lr", type=float, default=0.01)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--curve", action="store_true", help="print the ELBO per row after each epoch")
    a = ap.parse_args()
    if a.threads:
        torch.set_num_threads(a.threads)
    torch.manual_seed(a.seed)
    rng = np.random.default_rng(a.seed)
    load = lambda n: (np.load(f"{a.data}/x_{n}.npy"), np.loadtxt(f"{a.data}/y_{n}.txt", dtype=int))
    (x, y), (xt, yt) = load("train"), load("test")
    mu, sd = x.mean(0), x.std(0)
    sd[sd == 0] = 1
    x, xt = (x - mu) / sd, (xt - mu) / sd
    classes = int(y.max()) + 1
    z = kmeans(x, a.inducing, rng)
    _, _, vt = np.linalg.svd(x, full_matrices=False)
    p = vt[: a.hidden].T.copy()
    for j in range(a.hidden):
        big = p[np.abs(p[:, j]).argmax(), j]
        if big < 0:
            p[:, j] *= -1
    h = x @ p
    hidden = Layer(z, a.hidden, "gac", FixedLinearMean(p), 1e-5, median_distance(x))
    last = Layer(z @ p, classes, "rbf", ZeroMean(batch_shape=torch.Size([classes])), 1.0, median_distance(h))
    model = Model(hidden, last, classes).double()
    mll = DeepApproximateMLL(VariationalELBO(model.likelihood, model, num_data=len(x)))
    opt = torch.optim.Adam(model.parameters(), lr=a.lr)
    xs, ys = torch.as_tensor(x), torch.as_tensor(y)
    times, elbo = [], float("nan")
    print(
        f"gpytorch {gpytorch.__version__}, torch {torch.__version__}, {torch.get_num_threads()} threads; {blas_info()}"
    )
    for epoch in range(a.epochs):
        t0 = time.perf_counter()
        perm = torch.randperm(len(xs))
        total = 0.0
        for b in range(0, len(xs), a.batch_size):
            idx = perm[b : b + a.batch_size]
            with gpytorch.settings.num_likelihood_samples(a.samples):
                opt.zero_grad()
                loss = -mll(model(xs[idx]), ys[idx])
                loss.backward()
                opt.step()
            total += -loss.item() * len(idx) / len(xs)
        times.append(time.perf_counter() - t0)
        elbo = total
        if a.curve:
            print(f"epoch {epoch + 1}: ELBO per row {elbo:.4f}", flush=True)
    evaluate(model, lambda: model(torch.as_tensor(xt)), yt, classes, times, elbo)


if __name__ == "__main__":
    main()
