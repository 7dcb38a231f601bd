#!/usr/bin/env python3
"""The peer of `spdeshape-bench classify`: scikit-learn's SVC (libsvm, linear kernel, C = 1)
and AdaBoost (100 decision stumps, learning rate 1) under the same repeated stratified
k-fold CV on data of the same kind (uniform noise in [-1, 1], every second subject shifted
by 0.3 in the first 1% of the features), folds run on 2 processes.

    python3 -m venv target/peers && target/peers/bin/pip install scikit-learn numpy
    target/peers/bin/python scripts/bench-classify-peers.py [--subjects 500 --features 5000]
"""
import argparse
import time

import numpy as np
import sklearn
from sklearn.ensemble import AdaBoostClassifier
from sklearn.model_selection import StratifiedKFold, cross_val_score
from sklearn.svm import SVC
from sklearn.tree import DecisionTreeClassifier

p = argparse.ArgumentParser()
p.add_argument("--subjects", type=int, default=500)
p.add_argument("--features", type=int, default=5000)
p.add_argument("--folds", type=int, default=10)
p.add_argument("--repeats", type=int, default=10)
p.add_argument("--jobs", type=int, default=2)
p.add_argument("--only", choices=["svm", "adaboost"], help="run one classifier")
a = p.parse_args()

rng = np.random.default_rng(0)
y = (np.arange(a.subjects) % 2 == 0).astype(int)
x = rng.uniform(-1.0, 1.0, size=(a.subjects, a.features))
x[y == 1, : max(a.features // 100, 1)] += 0.3
print(f"{a.subjects} subjects x {a.features} features, {a.repeats} x {a.folds}-fold stratified CV, "
      f"{a.jobs} processes, scikit-learn {sklearn.__version__}")
for name, clf in [
    ("sklearn SVC(kernel=linear, C=1)", SVC(kernel="linear", C=1.0, tol=1e-3)),
    ("sklearn AdaBoost(stumps, 100, lr=1)",
     AdaBoostClassifier(DecisionTreeClassifier(max_depth=1), n_estimators=100, learning_rate=1.0)),
]:
    if a.only and not name.lower().startswith(f"sklearn {'svc' if a.only == 'svm' else 'adaboost'}"):
        continue
    t = time.perf_counter()
    accs = [cross_val_score(clf, x, y, cv=StratifiedKFold(a.folds, shuffle=True, random_state=r),
                            n_jobs=a.jobs).mean() for r in range(a.repeats)]
    print(f"  {name:<55} {time.perf_counter() - t:8.2f} s   ACC {np.mean(accs):.3f} ± {np.std(accs, ddof=1):.3f}")
