#!/usr/bin/env python3
"""Compare hybridcat's learner with a linear contextual bandit written here, on the same streams.

Each stream is one order of the sorting scenario (hybridcat.sorting.make_stream, the objects that
`hybridcat stream` writes). Both learners see every object, choose an action and are told whether
it was right; the learning curve is the cumulative number of wrong actions. The plot shows the
median over the streams and the band from the 10th to the 90th percentile.

    PYTHONPATH=build/python python3 examples/python/compare_learners.py --variant continuous \
        --streams 50 -o curves.png
"""

import argparse
import sys

import numpy as np

import hybridcat


class LinUcb:
    """Per action a ridge regression of the reward (+1 or -1) on the feature values, and the
    action with the highest upper confidence bound (alpha: its width). Ties go to a random one."""

    def __init__(self, actions, width, alpha, rng):
        self.actions = actions
        self.alpha = alpha
        self.rng = rng
        self.a = [np.eye(width) for _ in actions]
        self.b = [np.zeros(width) for _ in actions]

    def choose(self, x):
        scores = []
        for a, b in zip(self.a, self.b):
            inverse = np.linalg.inv(a)
            scores.append(inverse @ b @ x + self.alpha * np.sqrt(x @ inverse @ x))
        scores = np.array(scores)
        best = np.flatnonzero(scores >= scores.max() - 1e-12)
        return int(self.rng.choice(best))

    def learn(self, x, action, reward):
        self.a[action] += np.outer(x, x)
        self.b[action] += reward * x


def hybridcat_curve(stream, options, seed):
    learner = hybridcat.Learner(schema=stream["schema"], actions=stream["actions"],
                                options=options, seed=seed)
    wrong = []
    for values, correct in zip(stream["values"], stream["correct_actions"]):
        decision = learner.perceive(values)
        learner.reward(decision.action == correct)
        wrong.append(decision.action != correct)
    return np.cumsum(wrong)


def linucb_curve(stream, alpha, seed):
    actions = stream["actions"]
    bandit = LinUcb(actions, stream["values"].shape[1], alpha, np.random.default_rng(seed))
    wrong = []
    for x, correct in zip(stream["values"], stream["correct_actions"]):
        action = bandit.choose(x)
        right = actions[action] == correct
        bandit.learn(x, action, 1.0 if right else -1.0)
        wrong.append(not right)
    return np.cumsum(wrong)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--variant", default="continuous", choices=hybridcat.sorting.variants())
    parser.add_argument("--family", default="sorting", choices=hybridcat.sorting.families())
    parser.add_argument("--streams", type=int, default=50, help="orders to run (default 50)")
    parser.add_argument("--objects", type=int, default=100, help="objects per stream")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--alpha", type=float, default=0.25, help="LinUCB's confidence width")
    parser.add_argument("-o", "--out", default="learning_curves.png", help="the plot (PNG)")
    args = parser.parse_args()

    # hybridcat's learners get the seeds `hybridcat sort` gives run i, so that their figures
    # are those of `hybridcat sort --variant V --redraw` with the same seed.
    def seed(i):
        return hybridcat.sorting.learner_seed(args.seed, i)

    learners = {
        "hybridcat default": lambda s, i: hybridcat_curve(s, "default", seed(i)),
        "hybridcat reference (the paper)": lambda s, i: hybridcat_curve(s, "reference", seed(i)),
        f"LinUCB (alpha {args.alpha}, in Python)": lambda s, i: linucb_curve(s, args.alpha, i),
    }
    curves = {name: [] for name in learners}
    for i in range(args.streams):
        stream = hybridcat.sorting.make_stream(args.variant, objects=args.objects, seed=args.seed,
                                               family=args.family, order=i + 1, redraw=True)
        for name, run in learners.items():
            curves[name].append(run(stream, i))
        if sys.stderr.isatty():
            print(f"\rstreams {i + 1}/{args.streams}", end="", file=sys.stderr, flush=True)
    if sys.stderr.isatty():
        print(file=sys.stderr)

    print(f"{args.family}, {args.variant} features, {args.streams} streams of {args.objects} objects")
    print(f"{'learner':<36} {'wrong actions: median':>22} {'p10':>6} {'p90':>6}")
    for name, runs in curves.items():
        final = np.array([c[-1] for c in runs])
        print(f"{name:<36} {np.median(final):>22g} {np.percentile(final, 10):>6g} "
              f"{np.percentile(final, 90):>6g}")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(7, 4.5))
    steps = np.arange(1, args.objects + 1)
    for name, runs in curves.items():
        runs = np.array(runs)
        line, = axes.plot(steps, np.median(runs, axis=0), label=name)
        axes.fill_between(steps, np.percentile(runs, 10, axis=0), np.percentile(runs, 90, axis=0),
                          color=line.get_color(), alpha=0.15)
    axes.set_xlabel("objects presented")
    axes.set_ylabel("wrong actions so far")
    axes.set_title(f"{args.family}, {args.variant} features: median and 10th-90th percentile")
    axes.legend(loc="upper left")
    axes.grid(alpha=0.3)
    figure.tight_layout()
    figure.savefig(args.out, dpi=110)
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
