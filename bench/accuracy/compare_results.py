#!/usr/bin/python3
"""Two results folders of one case side by side, a voxel run against an exact one: the bit loads
and their shares, the cutters' removed volume and depth of cut (over the cutters removing at
least 1 % of the rock), and every contact part either engine found touching, as Markdown tables.

    compare_results.py VOXEL_DIR EXACT_DIR
"""
import json
import statistics
import sys


def summary(folder):
    with open(f"{folder}/summary.json") as f:
        return json.load(f)


def percent(a, b):
    """a against b, in per cent; None where b is 0."""
    return 100 * (a / b - 1) if b else None


def shown(value, unit="%", digits=2):
    return "–" if value is None else f"{value:+.{digits}f} {unit}"


def loads_table(voxel, exact):
    print("| load (mean) | voxel | exact | voxel − exact |")
    print("|---|---|---|---|")
    rows = [("WOB, N", "wob_N"), ("TOB, N·m", "tob_Nm"), ("side force, N", "side_force_N"), ("MSE, MPa", "mse_MPa")]
    for label, key in rows:
        v, e = voxel["loads"][key]["mean"], exact["loads"][key]["mean"]
        print(f"| {label} | {v:.2f} | {e:.2f} | {shown(percent(v, e))} |")
    for share in ("cutting", "rubbing", "blade", "gauge", "substrate", "body"):
        v = voxel["loads"]["shares"][share]["wob_N"]["mean"]
        e = exact["loads"]["shares"][share]["wob_N"]["mean"]
        print(f"| WOB of the {share}, N | {v:.1f} | {e:.1f} | {v - e:+.1f} N |")
    v, e = voxel["loads"]["rubbing_wob_pct"], exact["loads"]["rubbing_wob_pct"]
    print(f"| rubbing share of WOB | {v:.1f} % | {e:.1f} % | {v - e:+.1f} points |")
    v, e = voxel["removed_volume_per_rev_mm3"], exact["removed_volume_per_rev_mm3"]
    print(f"| removed volume per revolution, mm³ | {v:.1f} | {e:.1f} | {shown(percent(v, e), digits=3)} |")


def cutters_table(voxel, exact):
    total = sum(c["removed_volume_mm3"] for c in exact["cutters"])
    volume, depth = [], []
    for v, e in zip(voxel["cutters"], exact["cutters"]):
        if e["removed_volume_mm3"] < 0.01 * total:
            continue
        volume.append((abs(percent(v["removed_volume_mm3"], e["removed_volume_mm3"])), e["id"]))
        if e["depth_mm"]["mean"] > 0:
            depth.append((abs(percent(v["depth_mm"]["mean"], e["depth_mm"]["mean"])), e["id"]))
    if not volume:
        print("No cutter removes 1 % of the rock.")
        return
    print(f"| {len(volume)} cutters removing ≥ 1 % | median |difference| | largest (cutter) |")
    print("|---|---|---|")
    for label, values in (("removed volume", volume), ("mean depth of cut", depth)):
        if not values:
            continue
        worst = max(values)
        print(f"| {label} | {statistics.median(x for x, _ in values):.2f} % | {worst[0]:.2f} % (cutter {worst[1]}) |")


def contacts_table(voxel, exact):
    touching = [(v, e) for v, e in zip(voxel["contacts"], exact["contacts"])
                if v["max_area_mm2"] > 0 or e["max_area_mm2"] > 0]
    if not touching:
        print("No contact part touches the rock on either engine.")
        return
    print("| part | largest area, voxel / exact mm² | area voxel − exact | deepest, voxel / exact mm | steps in contact, voxel / exact |")
    print("|---|---|---|---|---|")
    for v, e in touching:
        print(f"| {e['part']} | {v['max_area_mm2']:.1f} / {e['max_area_mm2']:.1f} | "
              f"{shown(percent(v['max_area_mm2'], e['max_area_mm2']), digits=1)} | "
              f"{v['max_penetration_mm']:.3f} / {e['max_penetration_mm']:.3f} | "
              f"{v['steps_in_contact']} / {e['steps_in_contact']} |")


def main():
    voxel, exact = summary(sys.argv[1]), summary(sys.argv[2])
    loads_table(voxel, exact)
    print()
    cutters_table(voxel, exact)
    print()
    contacts_table(voxel, exact)


if __name__ == "__main__":
    main()
