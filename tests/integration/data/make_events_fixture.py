#!/usr/bin/env python3
"""Writes three_layers_events.run.json: a FIXTURE, not a real run.

It is three_layers.run.json (a real run of three_layers.yaml) with two
realised events added by hand, in the run.json fields for events: a jamming
of two cross-layer links over steps 4-6 and a spoofed robot from step 8 to the
end. The recorded values (lambda2, the run's value_name) are the real run's
(the events did not act on it); the resilience figures are computed from them
by their definitions (run.json format_version 3: value_before, value_min).
Used by the figure tests to check that events are drawn.
"""
import json
import os

here = os.path.dirname(os.path.abspath(__file__))
run = json.load(open(os.path.join(here, "three_layers.run.json")))
run["fixture"] = "hand-made from a real 3-layer run by make_events_fixture.py; not a run's output"
lam = [s[run["value_name"]] for s in run["steps"]]
last = len(lam) - 1


def resilience(start, end):
    before = lam[start - 1]
    stop = last if end is None else min(end, last)
    window = lam[start:stop + 1]
    recover = None
    for s in range(start if end is None else end + 1, last + 1):
        if lam[s] >= 0.95 * before:
            recover = s - start
            break
    return {"value_before": before, "value_min": min(window),
            "steps_to_recover": recover, "deficit": sum(max(0.0, before - v) for v in window)}


events = [
    {"name": "jam-cross", "plugin": "jamming-realised", "start": 4, "end": 6,
     "links": [["high.1", "low.1"], ["low.2", "ugv.2"]]},
    {"name": "spoof-ugv4", "plugin": "spoofing", "start": 8, "end": None, "robots": ["ugv.4"]},
]
for e in events:
    e["resilience"] = resilience(e["start"], e["end"])
run["events"] = events
for s in run["steps"]:
    k = s["step"]
    active = [e for e in events if e["start"] <= k and (e["end"] is None or k <= e["end"])]
    s["active_events"] = [e["name"] for e in active]
    s["jammed"] = [l for e in active for l in e.get("links", [])]
    s["spoofed"] = [r for e in active for r in e.get("robots", [])]
    s["failed"] = []
json.dump(run, open(os.path.join(here, "three_layers_events.run.json"), "w"), indent=1)
