"""ISO 9283 evaluation results as JSON-ready dicts (units in the keys) and text."""

from __future__ import annotations


def iso_json(res: dict) -> dict:
    import math

    mm, deg = 1e3, 180 / math.pi

    def r(x, s):
        return None if x is None else round(float(x) * s, 6) if math.isfinite(x) else None

    poses = {}
    for k, p in res["poses"].items():
        poses[k] = {"AP_mm": r(p.get("AP"), mm), "APx_mm": r(p.get("APx"), mm), "APy_mm": r(p.get("APy"), mm),
                    "APz_mm": r(p.get("APz"), mm), "APa_deg": r(p.get("APa"), deg), "APb_deg": r(p.get("APb"), deg),
                    "APc_deg": r(p.get("APc"), deg), "RP_mm": r(p.get("RP"), mm), "RPa_deg": r(p.get("RPa"), deg),
                    "RPb_deg": r(p.get("RPb"), deg), "RPc_deg": r(p.get("RPc"), deg), "cycles": p["cycles"],
                    "barycentre_mm": [round(float(v) * mm, 6) for v in p["barycentre"]],
                    "not_computable": p.get("not_computable") or None}
    out = {"poses": poses, "accuracy_measured": res["accuracy_measured"], "warnings": res["warnings"]}
    if "distance" in res:
        d = res["distance"]
        out["distance"] = {"AD_mm": r(d.get("AD"), mm), "RD_mm": r(d.get("RD"), mm), "D_c_mm": r(d.get("D_c"), mm),
                           "D_mean_mm": r(d.get("D_mean"), mm), "pairs": d["pairs"], "poses": d["poses"]}
    if "stabilization" in res:
        out["stabilization"] = {k: {"time_s": r(v["time"], 1), "cycles": v["cycles"], "band_mm": r(v["band"], mm)}
                                for k, v in res["stabilization"].items()}
        out["overshoot"] = {k: {"overshoot_mm": r(v["overshoot"], mm)} for k, v in res["stabilization"].items()}
    if "drift" in res:
        d = res["drift"]
        out["drift"] = {"dAP_mm": r(d["dAP"], mm), "dRP_mm": r(d["dRP"], mm), "RP_change_mm": r(d["RP_change"], mm),
                        "duration_h": round(d["duration_s"] / 3600, 4),
                        "window": d["window"]} | {f"{k}_deg": r(d[k], deg) for k in ("dAPa", "dAPb", "dAPc") if k in d}
    if "multidirectional" in res:
        out["multidirectional"] = {k: {"vAP_mm": r(v["vAP"], mm), "directions": v["directions"]}
                                   for k, v in res["multidirectional"].items()}
    if "path" in res:
        out["path"] = {"AT_mm": r(res["path"].get("AT"), mm), "RT_mm": r(res["path"]["RT"], mm),
                       "points": res["path"]["points"]}
    v = res["verdict"]
    out["verdict"] = {"pass": v.passed, "stated": v.stated,
                      "checks": [{"characteristic": c.characteristic, "family": c.family, "pose": c.pose or None,
                                  "value": None if c.value is None or not math.isfinite(c.value) else round(c.value, 9),
                                  "limit": c.limit,
                                  "unit": c.unit, "status": str(c.status), "pass": c.passed, "note": c.note or None}
                                 for c in v.checks]}
    return out


def iso_text(out: dict) -> str:
    from .text import table

    def f(v):
        return "—" if v is None else f"{v:.4f}"

    lines = ["ISO 9283 pose characteristics (mm, deg)" + ("" if out["accuracy_measured"] else
                                                          " — accuracy not measured: no command poses given")]
    rows = [[k, p["cycles"], f(p["AP_mm"]), f(p["RP_mm"]), f(p["APa_deg"]), f(p["APb_deg"]), f(p["APc_deg"]),
             f(p["RPa_deg"]), f(p["RPb_deg"]), f(p["RPc_deg"])] for k, p in out["poses"].items()]
    lines.append(table(["pose", "cycles", "AP", "RP", "APa", "APb", "APc", "RPa", "RPb", "RPc"], rows, "lrrrrrrrrr"))
    if "distance" in out:
        d = out["distance"]
        lines.append(f"distance {'-'.join(d['poses'])}: AD {f(d['AD_mm'])} mm, RD {f(d['RD_mm'])} mm ({d['pairs']} pairs)")
    if "stabilization" in out:
        lines.append("stabilisation: " + ", ".join(f"{k} {f(v['time_s'])} s / overshoot {f(out['overshoot'][k]['overshoot_mm'])} mm"
                                                   for k, v in out["stabilization"].items()))
    if "drift" in out:
        d = out["drift"]
        lines.append(f"drift over {d['duration_h']:.2f} h: AP {f(d['dAP_mm'])} mm, RP {f(d['dRP_mm'])} mm "
                     f"(|value at start − value at end|; RP {'grew' if d['RP_change_mm'] > 0 else 'shrank'} by "
                     f"{abs(d['RP_change_mm']):.4f} mm)")
    for w in out["warnings"]:
        lines.append(f"warning: {w}")
    v = out["verdict"]
    if v["stated"]:
        lines.append(("PASS" if v["pass"] else "FAIL") + f": {sum(c['pass'] for c in v['checks'])} of {v['stated']} "
                     "stated characteristics within specification")
        for c in v["checks"]:
            if c["status"] == "fail":
                lines.append(f"  FAIL {c['characteristic']}: {c['value']:.4f} > {c['limit']:.4f} {c['unit']}")
            elif not c["pass"]:
                lines.append(f"  {c['status'].upper()} {c['characteristic']}: {c['note']}")
    return "\n".join(lines)


# --------------------------------------------------------------------------- #
# the test plan


def _mm(v):
    return [round(float(x) * 1e3, 3) for x in v]


def plan_json(plan) -> dict:
    """JSON of a :class:`cellplan.iso.plan.TestPlan`: base-frame and world-frame coordinates, mm and deg."""
    import math

    rpy_deg = [math.degrees(v) for v in plan.rpy]
    pl = plan.plane
    return {
        "robot": plan.robot, "frame": "base", "centre_mm": _mm(plan.centre),
        "centre_world_mm": _mm(plan.world(plan.centre)),
        "centre_source": plan.centre_source, "edge_mm": round(plan.edge * 1e3, 3),
        "plane": {"corners": pl["corners"], "points_mm": [_mm(q) for q in pl["points_m"]],
                  "normal": [round(float(v), 6) for v in pl["normal"]], "diagonal_mm": round(pl["diagonal_m"] * 1e3, 3)},
        "poses": {k: {"xyz_mm": _mm(p), "rpy_deg": rpy_deg} for k, p in plan.points.items()},
        "poses_world": {k: {"xyz_mm": _mm(plan.world(p))} for k, p in plan.points.items()},
        "sequence_rows": len(plan.sequence),
        "notes": list(plan.notes),
        "reach_edge_mm": None if plan.reach_edge is None else round(plan.reach_edge * 1e3, 3),
    }


def sequence_csv(plan) -> str:
    """The command sequence as CSV: one row per commanded pose, in the order ISO 9283 runs them."""
    import csv
    import io
    import math

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["test", "cycle", "step", "pose", "x_mm", "y_mm", "z_mm", "a_deg", "b_deg", "c_deg",
                "load_pct", "velocity_pct", "note"])
    rpy = [math.degrees(v) for v in plan.rpy]
    for row in plan.sequence:
        w.writerow([row["test"], row["cycle"], row["step"], row["pose"], *_mm(plan.points[row["pose"]]), *rpy,
                    row["load_pct"], row["velocity_pct"], row.get("note", "")])
    return buf.getvalue()


def plan_text(plan, csv_file=None) -> str:
    from .text import table

    j = plan_json(plan)
    rpy = ",".join(f"{v:g}" for v in j["poses"]["P1"]["rpy_deg"])
    lines = [f"robot {plan.robot}: ISO 9283 test cube, centre {j['centre_mm']} mm in the base frame "
             f"({j['centre_world_mm']} mm in the world frame; {plan.centre_source}), edge {j['edge_mm']:.1f} mm",
             f"measuring plane C1-C2-C7-C8, diagonal {j['plane']['diagonal_mm']:.1f} mm; P2-P5 at 10 % of it "
             f"from the corners; tool rpy {rpy} deg (base frame)"]
    rows = [[k] + [f"{v:.1f}" for v in p["xyz_mm"]] + [f"{v:.1f}" for v in j["poses_world"][k]["xyz_mm"]]
            for k, p in j["poses"].items()]
    lines.append(table(["pose", "base x mm", "base y mm", "base z mm", "world x mm", "world y mm", "world z mm"],
                       rows, "lrrrrrr"))
    lines += [f"note: {n}" for n in plan.notes]
    lines.append(f"sequence: {len(plan.sequence)} command rows (pose, distance, stabilisation at 100/50/10 % velocity "
                 "and 100/10 % load; drift 8 h)" + (f", written to {csv_file}" if csv_file and csv_file != "-" else ""))
    return "\n".join(lines)
