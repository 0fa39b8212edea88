"""``okami-plan``: turn one human demo into a reference plan directory, with figures.

    okami-plan --demo demos/salt.hdf5 --out plans/salt
    okami-plan --task drawer --out plans/drawer          # the bundled default demo (recorded on first use)
    okami-plan --release annotations/human_demo/salt --out plans/salt   # the OKAMI release's own files
    OKAMI_VLM_BASE_URL=… OKAMI_VLM_MODEL=… okami-plan --demo … --out … --vlm

Writes ``plan.json`` + ``arrays.npz`` (see :mod:`okami_expert.plan`), ``speed.png`` (keypoint speed
with the keyframes) and ``keyframes.png`` (a contact sheet with masks and labels). From a release
folder it also writes ``demo.hdf5``, the folder converted to a demo file (for ``okami-imitate --demo``).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from okami_envs.cli import ArgumentParser


def main(argv: list[str] | None = None) -> int:
    p = ArgumentParser(prog="okami-plan", description=__doc__.splitlines()[0])
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--demo", type=Path, help="demo file (.hdf5, the OKAMI layout)")
    src.add_argument("--task", help="use the bundled default demo of this task (demonstrator 1, layout 0, noise 1)")
    src.add_argument(
        "--release",
        type=Path,
        help="an OKAMI release annotation folder (config.json, smplh_traj.pkl, masks.npz, hamer/vitpose_res.npz)",
    )
    p.add_argument("--fps", type=float, default=30.0, help="with --release: the video's frame rate (not in its files)")
    p.add_argument("--out", type=Path, required=True, help="plan directory to write")
    p.add_argument(
        "--vlm",
        action="store_true",
        help="ask a VLM (OKAMI_VLM_BASE_URL, OKAMI_VLM_MODEL, OKAMI_VLM_API_KEY) for objects, targets, references",
    )
    p.add_argument("--no-figures", action="store_true", help="skip speed.png and keyframes.png")
    args = p.parse_args(argv)

    from okami_envs.cli import OutputError, check_writable, usage_error
    from okami_envs.human.demo_file import DemoFileError, read_demo
    from okami_expert.plan import save_plan
    from okami_expert.planner import MasksMissing, Planner
    from okami_expert.vlm import VLMError, VLMNotConfigured

    try:
        check_writable(args.out, "--out", is_dir=True)
        if args.task:
            from okami_envs.human.bundled import default_demo

            demo_path = default_demo(args.task)
        elif args.release:
            from okami_envs.human.demo_file import write_demo
            from okami_envs.human.okami_release import load_okami_release_folder

            released = load_okami_release_folder(args.release, fps=args.fps)
            demo_path = write_demo(args.out / "demo.hdf5", released)
            pl = released.meta["placement"]
            print(
                f"{args.release}: track of {released.meta['track_frames']} frames "
                f"({released.meta['track_fps']:.1f} fps) placed on {pl['inliers']}/{pl['keypoints']} lifted hand "
                f"keypoints (median residual {1000 * pl['residual_m']:.1f} mm, scale {pl['scale']:.3f}) → {demo_path}"
            )
        else:
            demo_path = args.demo
        vlm = None
        if args.vlm:
            from okami_expert.identify import VLMObjectIdentifier

            vlm = VLMObjectIdentifier()
        t0 = time.perf_counter()
        demo = read_demo(demo_path)
        plan = Planner(identifier=vlm).plan_file(demo_path, demo=demo)
        dt = time.perf_counter() - t0
        if vlm is not None:
            plan.info["vlm_log"] = vlm.log
        save_plan(plan, args.out)
        if not args.no_figures:
            from okami_expert.plan_figures import contact_sheet, speed_plot

            speed_plot(plan, args.out / "speed.png")
            contact_sheet(plan, demo, args.out / "keyframes.png")
    except (OutputError, DemoFileError, MasksMissing, VLMNotConfigured, VLMError, ValueError) as e:
        return usage_error(p.prog, e)
    print(
        f"{demo_path}: {plan.demo['n_frames']} frames at {plan.demo['fps']:g} fps, planned in {dt:.2f} s "
        f"(task-relevant: {', '.join(plan.task_relevant_objects) or 'none'})"
    )
    for i, s in enumerate(plan.steps):
        ref = f" → {s.reference_object} ({s.relation})" if s.reference_object else ""
        print(
            f"  step {i}: frames {s.start_frame:4d}–{s.end_frame:4d}  {s.segment_type:12s} {s.moving_arm:5s} arm  "
            f"{s.target_object}{ref}"
        )
    print(
        f"plan: {args.out / 'plan.json'}"
        + ("" if args.no_figures else f", figures: {args.out / 'speed.png'}, {args.out / 'keyframes.png'}")
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
