"""The case studies' table (bench/case-studies/run.sh) from their results folders.

    case_studies.py DIR

DIR holds case1-motor-deep-cone/, case1-motor-shallow-cone/, case2-substrate-rubbing/,
case2-substrate-rubbing-redesign/ (results folders) and case3-rop-sweep/ (a sweep folder).
Prints Markdown: per case what the paper's story reads off the results.
"""
import csv
import json
import os
import sys

# A blade top rubs from this penetration on (mm): far above the engines' contact noise, far
# below a voxel of the default size.
ONSET_PENETRATION_MM = 0.1


def summary(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def cone_cutters(s):
    """The cutters on the profile's cone line (its steepest profile angle)."""
    cone = min(c["profile_angle_deg"] for c in s["cutters"])
    return [c for c in s["cutters"] if c["profile_angle_deg"] < cone + 1e-9]


def p2p_over_mean(stats):
    return stats["p2p"] / stats["mean"] if stats["mean"] else float("nan")


def cv_of(stats):
    """The coefficient of variation, NaN where summary.json has none (a cutter cutting nothing)."""
    return stats["cv"] if stats["cv"] is not None else float("nan")


def case1(root):
    print("### Case #1: cone cutters on a bent motor (1 deg bend, 40 + 160 rpm, 25 m/h)\n")
    print("| bit | cutter | r mm | section CV | section p2p/mean | depth CV | depth p2p/mean | Ft CV | Fn CV"
          " | Ft max N | out of rock % |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    means = {}
    for name in ("deep", "shallow"):
        s = summary(os.path.join(root, f"case1-motor-{name}-cone"))
        cutters = cone_cutters(s)
        for c in cutters:
            print(f"| {name} | {c['id']} (b{c['blade']}) | {c['radius_mm']:.1f} | {cv_of(c['section_mm2']):.2f} "
                  f"| {p2p_over_mean(c['section_mm2']):.2f} | {cv_of(c['depth_mm']):.2f} "
                  f"| {p2p_over_mean(c['depth_mm']):.2f} | {cv_of(c['ft_N']):.2f} | {cv_of(c['fn_N']):.2f} "
                  f"| {c['ft_N']['max']:.0f} | {c['out_of_rock_pct']:.0f} |")
        n = len(cutters)
        means[name] = (sum(cv_of(c["section_mm2"]) for c in cutters) / n,
                       sum(c["out_of_rock_pct"] for c in cutters) / n, s)
    print()
    for name, (cv, out, s) in means.items():
        loads = s["loads"]
        print(f"- {name} cone: mean section CV of its cone cutters {cv:.2f}, out of the rock {out:.0f} % of the "
              f"steps; WOB {loads['wob_N']['mean'] / 1e3:.2f} kN, TOB {loads['tob_Nm']['mean']:.0f} N·m, "
              f"rubbing {loads['rubbing_wob_pct']:.1f} % of WOB, {s['measured_revolutions']:.0f} measured revolutions")
    print()


def case2(root):
    print("### Case #2: one cutter's substrate (build, 20 m/h, 120 rpm)\n")
    print("| bit | rubbing parts (area mm², penetration mm, mean Fn N) | rubbing % of WOB | blade 1 row 2: "
          "removed mm³, mean section mm² |")
    print("|---|---|---|---|")
    for name, label in (("case2-substrate-rubbing", "back rake 0°"),
                        ("case2-substrate-rubbing-redesign", "back rake 10°")):
        s = summary(os.path.join(root, name))
        parts = [f"{c['part']} ({c['max_area_mm2']:.1f}, {c['max_penetration_mm']:.2f}, {c['mean_fn_N']:.0f})"
                 for c in s["contacts"] if c["max_area_mm2"] > 0]
        edited = next(c for c in s["cutters"] if c["blade"] == 1 and c["row"] == 2)
        print(f"| {label} | {', '.join(parts) or 'none'} | {s['loads']['rubbing_wob_pct']:.1f} "
              f"| {edited['removed_volume_mm3']:.0f}, {edited['section_mm2']['mean']:.2f} |")
    print()


def case3(root):
    folder = os.path.join(root, "case3-rop-sweep")
    with open(os.path.join(folder, "sweep.csv")) as f:
        rows = list(csv.DictReader(f))
    first = summary(os.path.join(folder, rows[0]["folder"]))
    rpm = first["config"]["motion"]["rpm"]
    template = first["config"]["bit"]["template"]
    exposure = first["config"]["bit"]["cutter"]["exposure"]
    print(f"### Case #3: blade tops at extreme ROP ({template}, helix at {rpm:g} rpm, exposure {exposure:g} mm)\n")
    print("| ROP m/h | depth of cut mm/rev | / exposure | blade max area mm² | blade max penetration mm"
          " | blade % of WOB | rubbing % of WOB | WOB kN |")
    print("|---|---|---|---|---|---|---|---|")
    onset = None
    for r in rows:
        doc = float(r["doc_per_rev_mm"])
        penetration = float(r["blade_max_penetration_mm"])
        if onset is None and penetration > ONSET_PENETRATION_MM:
            onset = (float(r["motion.rop"]), doc)
        print(f"| {float(r['motion.rop']):g} | {doc:.2f} | {doc / exposure:.2f} | {float(r['blade_max_area_mm2']):.1f} "
              f"| {penetration:.2f} | {float(r['blade_wob_pct']):.1f} | {float(r['rubbing_wob_pct']):.1f} "
              f"| {float(r['wob_N_mean']) / 1e3:.1f} |")
    print()
    if onset:
        print(f"- onset (first blade penetration over {ONSET_PENETRATION_MM} mm): {onset[0]:g} m/h, "
              f"{onset[1]:.2f} mm per revolution = {onset[1] / exposure:.2f} x the exposure")
    else:
        print("- no blade top rubs over the sweep")
    print()


def main():
    root = sys.argv[1]
    case1(root)
    case2(root)
    case3(root)


if __name__ == "__main__":
    main()
