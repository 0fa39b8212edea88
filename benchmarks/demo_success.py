"""Synthetic human demos: success rate and recording speed per task × demonstrator preset over seeds.

    .venv/bin/python benchmarks/demo_success.py --tasks salt drawer --seeds 0 1 2 3 4 5

Prints one row per (task, preset): successes / seeds, the failing seeds, and seconds of recording per
second of demo (the target is ≤ 6: a 10-s demo in ≤ 60 s).
"""

from __future__ import annotations

import argparse
import time

from okami_envs.human.demo_scene import DemoScene
from okami_envs.human.demonstrator import PRESETS, Recorder
from okami_envs.tasks import TASKS


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--tasks", nargs="+", default=["salt", "drawer"])
    p.add_argument("--presets", nargs="+", type=int, default=[1, 2, 3])
    p.add_argument("--seeds", nargs="+", type=int, default=list(range(6)))
    args = p.parse_args()
    print(f"{'task':8s} {'preset':>6s} {'success':>9s} {'rec s / demo s':>15s}  failing seeds")
    for task in args.tasks:
        for preset in args.presets:
            ok, fails, rec_s, demo_s = 0, [], 0.0, 0.0
            scene = DemoScene(TASKS[task], PRESETS[preset].shape)
            for seed in args.seeds:
                scene.reset(seed)
                t = time.perf_counter()
                try:
                    demo, _ = Recorder(scene, PRESETS[preset], show_progress=False).run(
                        scene.task.human_demo_script(scene)
                    )
                except RuntimeError as e:  # target out of reach
                    fails.append(f"{seed} ({e})")
                    continue
                rec_s += time.perf_counter() - t
                demo_s += demo.n_frames / demo.fps
                if scene.task.success(scene.model, scene.data):
                    ok += 1
                else:
                    fails.append(str(seed))
            scene.close()
            print(
                f"{task:8s} {preset:6d} {ok:4d}/{len(args.seeds):<4d} {rec_s / max(demo_s, 1e-9):15.2f}  "
                f"{', '.join(fails) or '-'}",
                flush=True,
            )


if __name__ == "__main__":
    main()
