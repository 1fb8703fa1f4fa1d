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
                    "barycentre_mm": [round(float(v) * mm, 6) for v in p["barycentre"]]}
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
        out["drift"] = {"dAP_mm": r(d["dAP"], mm), "dRP_mm": r(d["dRP"], mm), "duration_h": round(d["duration_s"] / 3600, 4),
                        "window": d["window"]} | {f"{k}_deg": r(d[k], deg) for k in ("dAPa", "dAPb", "dAPc") if k in d}
    if "multidirectional" in res:
        out["multidirectional"] = {k: {"vAP_mm": r(v["vAP"], mm), "directions": v["directions"]}
                                   for k, v in res["multidirectional"].items()}
    if "path" in res:
        out["path"] = {"AT_mm": r(res["path"].get("AT"), mm), "RT_mm": r(res["path"]["RT"], mm),
                       "points": res["path"]["points"]}
    out["verdict"] = res["verdict"]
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
        lines.append(f"drift over {d['duration_h']:.2f} h: AP {f(d['dAP_mm'])} mm, RP {f(d['dRP_mm'])} mm")
    for w in out["warnings"]:
        lines.append(f"warning: {w}")
    v = out["verdict"]
    if v["stated"]:
        lines.append(("PASS" if v["pass"] else "FAIL") + f": {sum(c['pass'] for c in v['checks'])} of {v['stated']} "
                     "stated characteristics within specification")
        for c in v["checks"]:
            if not c["pass"]:
                lines.append(f"  FAIL {c['characteristic']}: {c['value']:.4f} > {c['limit']:.4f} {c['unit']}")
    return "\n".join(lines)
