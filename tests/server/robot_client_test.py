"""The example robot client against a real `hybridcat serve`: the same decisions as `hybridcat
sort --stream`, and no acknowledged step lost when the server is killed mid-run."""

import json
import os
import random
import subprocess
import sys
import tempfile
import time
import unittest

from serve_process import HYBRIDCAT, Serve

CLIENT = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "robot_client.py")


def run(*args):
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout


class RobotClientTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.kb = os.path.join(self.dir.name, "lab.db")

    def tearDown(self):
        self.dir.cleanup()

    def stream(self, variant, seed):
        path = os.path.join(self.dir.name, f"{variant}_{seed}.csv")
        run(HYBRIDCAT, "stream", "--variant", variant, "--seed", str(seed), "-o", path)
        return path

    def sorted_by_cli(self, stream):
        summary = json.loads(run(HYBRIDCAT, "sort", "--stream", stream, "--json", "--trace"))
        return summary["runs"][0]

    def test_the_api_decides_as_the_command_line_does(self):
        for variant, seed in (("exact", 1), ("uncertain", 2)):
            with self.subTest(variant=variant):
                stream = self.stream(variant, seed)
                expected = self.sorted_by_cli(stream)
                kb = os.path.join(self.dir.name, f"{variant}.db")
                with Serve(kb, "--seed", str(expected["seed"])) as server:
                    out = run(sys.executable, CLIENT, server.url, stream, "--json")
                decisions = [json.loads(line) for line in out.splitlines()]
                self.assertEqual([d["action"] for d in decisions],
                                 [t["action"] for t in expected["trace"]])
                self.assertEqual([d["rule"] for d in decisions],
                                 [t["rule"] for t in expected["trace"]])
                wrong = sum(d["action"] != d["correct_action"] for d in decisions)
                self.assertEqual(wrong, expected["wrong_actions"])

    def test_a_second_writer_is_refused_and_readers_read_beside_the_server(self):
        with Serve(self.kb) as server:
            decision = server.call("POST", "/api/objects", {"values": [1, 0, 0, 0, 1, 0]})
            server.call("POST", f"/api/objects/{decision['id']}/reward", {"reward": "+"})
            second = subprocess.run([HYBRIDCAT, "serve", "--kb", self.kb, "--port", "0"],
                                    capture_output=True, text=True, timeout=60)
            self.assertEqual(second.returncode, 4)
            self.assertIn(f"in use by process {server.process.pid}", second.stderr)
            shown = json.loads(run(HYBRIDCAT, "kb", "--kb", self.kb, "show", "--json"))
            self.assertEqual(shown["episodes"], 1)

    def test_kill_9_loses_no_acknowledged_step_and_stores_none_twice(self):
        stream = self.stream("exact", 3)
        server = Serve(self.kb).start()
        client = subprocess.Popen(
            [sys.executable, CLIENT, server.url, stream, "--json", "--retry", "60"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        port = server.url.rsplit(":", 1)[1].strip("/")
        rng = random.Random(7)
        for _ in range(20):
            time.sleep(rng.uniform(0.005, 0.05))
            server.kill()
            server = Serve(self.kb, port=int(port))
            # The port may linger for a moment after the kill.
            for attempt in range(100):
                try:
                    server.start()
                    break
                except RuntimeError:
                    time.sleep(0.05)
            else:
                self.fail("the server did not restart")
        out, err = client.communicate(timeout=300)
        self.assertEqual(client.returncode, 0, err)
        acknowledged = [json.loads(line) for line in out.splitlines()]
        self.assertEqual(len(acknowledged), 100)
        episodes = {e["id"]: e for e in server.call("GET", "/api/history")["episodes"]}
        server.kill()
        for step in acknowledged:
            self.assertIn(step["episode"], episodes)
            episode = episodes[step["episode"]]
            self.assertEqual(episode["source"], f"{stream}:{step['object']}")
            self.assertEqual(episode["decision"]["action"], step["action"])
        # Exactly once: every object one episode, in the stream's order.
        self.assertEqual([e["source"] for e in sorted(episodes.values(), key=lambda e: e["id"])],
                         [f"{stream}:{i}" for i in range(1, 101)])


if __name__ == "__main__":
    unittest.main()
