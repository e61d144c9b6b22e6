#!/usr/bin/env python3
"""A robot that sorts objects with a `hybridcat serve` supervisor, using only Python's standard
library (docs/api.md).

It reads a stream of objects (`hybridcat stream -o objects.csv`), shows each one to the server
as feature values, performs the action the server decides, and answers with the right action
as the stream's supervisor knows it. It prints each decision and, at the end, the wrong actions.

    hybridcat serve --kb lab.db --port 8080 &
    python3 examples/robot_client.py http://127.0.0.1:8080/ objects.csv

With --retry it rides out a server that goes away and comes back: each object is sent with a
request id, so an object whose answer was lost on the way is shown again without being stored
twice.
"""

import argparse
import csv
import http.client
import json
import sys
import time
import urllib.error
import urllib.request


class ServerGone(Exception):
    """The server did not answer at all (not running, restarting)."""


class Refused(Exception):
    """The server answered with an error."""

    def __init__(self, status, message):
        super().__init__(f"HTTP {status}: {message}")
        self.status = status


def call(base, token, method, path, body=None):
    data = None if body is None else json.dumps(body).encode()
    request = urllib.request.Request(base.rstrip("/") + path, data=data, method=method)
    if data is not None:
        request.add_header("Content-Type", "application/json")
    if token:
        request.add_header("Authorization", "Bearer " + token)
    try:
        with urllib.request.urlopen(request, timeout=30) as response:
            return json.load(response)
    except urllib.error.HTTPError as error:
        try:
            message = json.load(error).get("error", "")
        except ValueError:
            message = ""
        raise Refused(error.code, message) from None
    except (urllib.error.URLError, http.client.HTTPException, ConnectionError,
            TimeoutError) as error:  # HTTPException: the answer was cut off
        raise ServerGone(str(error)) from None


def read_stream(path):
    """The objects of a stream CSV file: (type, values, correct action)."""
    with open(path, newline="") as f:
        rows = csv.reader(line for line in f if not line.startswith("#"))
        header = next(rows)
        features = [i for i, name in enumerate(header) if name not in ("type", "correct_action")]
        kind = header.index("type") if "type" in header else None
        correct = header.index("correct_action")
        for row in rows:
            if row:
                yield (row[kind] if kind is not None else "",
                       [float(row[i]) for i in features], row[correct])


def sort_one(base, token, source, values, correct):
    """Shows one object and answers it; returns (decision, stored episode). The object's source
    is its request id: showing it again after a lost answer gets the stored episode."""
    pending = call(base, token, "GET", "/api/state")["pending"]
    if pending is not None and pending["request_id"] != source:  # another client's, or stale
        call(base, token, "POST", f"/api/objects/{pending['id']}/discard")
    shown = call(base, token, "POST", "/api/objects",
                 {"values": values, "source": source, "request_id": source})
    if shown.get("already_stored"):
        return shown["episode"]["decision"], shown["episode"]
    answer = call(base, token, "POST", f"/api/objects/{shown['id']}/reward",
                  {"correct_action": correct})
    return shown["decision"], answer["episode"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("url", help="the server's address, as `hybridcat serve` prints it")
    parser.add_argument("stream", help="a stream CSV file (hybridcat stream -o FILE)")
    parser.add_argument("--token", help="the server's token, when it has one")
    parser.add_argument("--retry", type=float, default=0.0,
                        help="seconds to keep trying while the server is away (0: fail)")
    parser.add_argument("--json", action="store_true",
                        help="print one JSON object per decision instead of text")
    args = parser.parse_args()

    wrong = 0
    objects = list(read_stream(args.stream))
    for index, (kind, values, correct) in enumerate(objects, start=1):
        source = f"{args.stream}:{index}"
        deadline = time.monotonic() + args.retry
        while True:
            try:
                decision, episode = sort_one(args.url, args.token, source, values, correct)
                break
            except (ServerGone, Refused) as error:
                gone = isinstance(error, ServerGone) or error.status == 409
                if not gone or time.monotonic() > deadline:
                    print(f"robot_client: object {index}: {error}", file=sys.stderr)
                    return 1
                time.sleep(0.1)
        action = decision["action"]
        wrong += action != correct
        if args.json:
            print(json.dumps({"object": index, "type": kind, "action": action,
                              "rule": decision["rule"], "correct_action": correct,
                              "episode": episode["id"]}), flush=True)
        else:
            verdict = "right" if action == correct else f"wrong, it was {correct}"
            print(f"object {index} ({kind}): {action} by {decision['rule']}, "
                  f"{verdict}; stored episode {episode['id']}", flush=True)
    if not args.json:
        print(f"{len(objects)} objects, {wrong} wrong action{'' if wrong == 1 else 's'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
