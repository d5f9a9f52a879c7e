#!/usr/bin/python3
"""Summarises the JSON lines of tools/dds_docking.sh: per file, the success rate, clean
exits, the docking time, the features' one-way latency (each run reports its median and
p99: their median over the runs, the largest p99, and pooled over all runs' messages the
share slower than 1 ms), and for netns runs the bytes per
second each way on the mother's link (all UDP: data, acknowledgements, discovery) against
the camera images' rate.

    /usr/bin/python3 tools/link_report.py RUNS.jsonl [RUNS.jsonl ...]
"""
import json
import statistics
import sys


def summarise(path):
    runs = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                runs.append(json.loads(line))
            except json.JSONDecodeError as e:
                sys.exit("link_report.py: %s:%d: not JSON (%s)" % (path, number, e))
    if not runs:
        sys.exit("link_report.py: %s: no runs" % path)
    docked = [r for r in runs if r["world"]["success"]]
    clean = [r for r in runs if r["exit_codes"] == {"world": 0, "child": 0, "mother": 0}]
    lat = [r["mother"]["latency_ms"] for r in runs if r.get("mother")]
    times = [r["world"]["time_s"] for r in docked]
    wall = [r["world"]["time_s"] / r["world"]["realtime_factor"] for r in runs if r["world"]["realtime_factor"]]
    image_rate = statistics.median(r["world"]["transport"]["image_bytes_per_s"] for r in runs)
    out = {
        "file": path,
        "link": runs[0].get("link_kind", "netns"),
        "loss_percent": runs[0]["loss_percent"],
        "runs": len(runs),
        "docked": len(docked),
        "clean_exits": len(clean),
        "time_s_median": statistics.median(times) if times else None,
        "latency_ms_median_of_medians": statistics.median(l["median"] for l in lat) if lat else None,
        "latency_ms_p99_median": statistics.median(l["p99"] for l in lat) if lat else None,
        "latency_ms_p99_max": max(l["p99"] for l in lat) if lat else None,
        # Pooled over every run's messages: the share slower than 1 ms (p99 <= 1 ms iff <= 1 %).
        "latency_over_1ms_percent": (100.0 * sum(l["over_1"] for l in lat) / max(sum(l["count"] for l in lat), 1)
                                     if lat and all("over_1" in l for l in lat) else None),
        "image_bytes_per_s": image_rate,
    }
    links = [r for r in runs if r.get("link")]
    if links:
        rate = lambda key: statistics.median(
            r["link"][key]["bytes"] / w for r, w in zip(links, wall) if w > 0)
        out["to_mother_bytes_per_s"] = rate("arrived")
        out["from_mother_bytes_per_s"] = rate("sent")
        arrived = sum(r["link"]["arrived"]["packets"] for r in links)
        out["dropped_percent"] = 100.0 * sum(r["link"]["dropped"]["packets"] for r in links) / max(arrived, 1)
        out["features_rexmit_bytes_median"] = statistics.median(
            r["child"]["features_writer"].get("rexmit_bytes", 0) for r in links if r.get("child"))
        # Seconds the features writer spent retransmitting (the child's report converts
        # Cyclone's nanoseconds, time_rexmit, into time_rexmit_s).
        out["features_time_rexmit_s_median"] = statistics.median(
            r["child"]["features_writer"].get("time_rexmit_s", 0.0) for r in links if r.get("child"))
    return out


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    rows = [summarise(p) for p in sys.argv[1:]]
    fmt = lambda v, spec: "-" if v is None else format(v, spec)
    print("| link | loss | docked | clean exits | time (median) | latency median | p99 (median / max) | > 1 ms (pooled) | to mother | from mother | images |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print("| %s | %d %% | %d / %d | %d / %d | %s s | %s ms | %s / %s ms | %s %% | %s | %s | %s |" % (
            r["link"], r["loss_percent"], r["docked"], r["runs"], r["clean_exits"], r["runs"],
            fmt(r["time_s_median"], ".2f"), fmt(r["latency_ms_median_of_medians"], ".3f"),
            fmt(r["latency_ms_p99_median"], ".2f"), fmt(r["latency_ms_p99_max"], ".2f"),
            fmt(r["latency_over_1ms_percent"], ".2f"),
            fmt(r.get("to_mother_bytes_per_s"), ".0f") + (" B/s" if "to_mother_bytes_per_s" in r else ""),
            fmt(r.get("from_mother_bytes_per_s"), ".0f") + (" B/s" if "from_mother_bytes_per_s" in r else ""),
            "%.1f MB/s" % (r["image_bytes_per_s"] / 1e6)))
    print()
    print(json.dumps(rows, indent=1))


if __name__ == "__main__":
    try:
        main()
    except BrokenPipeError:  # piped into head
        sys.exit(0)
