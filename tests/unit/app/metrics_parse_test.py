#!/usr/bin/env python3
"""The /metrics text (server and VDA 5050 bridge) read back by the Prometheus client library's own
text-format parser (python3-prometheus-client), so the format is checked by code we did not write.
Usage: metrics_parse_test.py <metrics_dump binary>"""
import subprocess
import sys
import unittest

from prometheus_client.parser import text_string_to_metric_families

DUMP = sys.argv.pop(1) if len(sys.argv) > 1 else None


def parse(kind=None):
    text = subprocess.run([DUMP] + ([kind] if kind else []), check=True, capture_output=True,
                          text=True).stdout
    families = {f.name: f for f in text_string_to_metric_families(text)}
    # Every line is a comment or a sample the parser accounted for.
    samples = sum(len(f.samples) for f in families.values())
    lines = [l for l in text.splitlines() if l and not l.startswith("#")]
    assert samples == len(lines), (samples, len(lines), text)
    return families


def value(family, name, **labels):
    for s in family.samples:
        if s.name == name and s.labels == labels:
            return s.value
    raise AssertionError(f"no sample {name}{labels} in {family.samples}")


class ServerMetrics(unittest.TestCase):
    def setUp(self):
        self.f = parse()

    def test_names_types_and_values(self):
        expected = {
            "roomwise_connected_robots": ("gauge", 3),
            "roomwise_event_streams": ("gauge", 1),
            "roomwise_tasks_up": ("gauge", 1),
            "roomwise_robot_streams": ("gauge", 4),
        }
        for name, (kind, v) in expected.items():
            self.assertEqual(self.f[name].type, kind, name)
            self.assertEqual(value(self.f[name], name), v, name)
        # The parser strips _total from counter family names; the samples keep it.
        for name, v in {"roomwise_measurements_ingested": 42, "roomwise_database_errors": 7,
                        "roomwise_snapshot_loads": 11, "roomwise_snapshot_shared": 9}.items():
            self.assertEqual(self.f[name].type, "counter", name)
            self.assertEqual(value(self.f[name], name + "_total"), v, name)
        rejected = self.f["roomwise_measurements_rejected"]
        self.assertEqual(value(rejected, "roomwise_measurements_rejected_total",
                               reason="unknown_door"), 2)
        self.assertEqual(value(rejected, "roomwise_measurements_rejected_total",
                               reason="too_old"), 0)

    def test_escaped_label_values_round_trip(self):
        tasks = self.f["roomwise_tasks"]
        self.assertEqual(value(tasks, "roomwise_tasks", status="Pending", type="Execute"), 5)
        self.assertEqual(value(tasks, "roomwise_tasks", status='Odd "quoted" \\ status',
                               type="Charging"), 1)

    def test_request_histogram(self):
        h = self.f["roomwise_task_request_seconds"]
        self.assertEqual(h.type, "histogram")
        n = "roomwise_task_request_seconds"
        self.assertEqual(value(h, n + "_bucket", le="0.001"), 1)
        self.assertEqual(value(h, n + "_bucket", le="0.005"), 2)
        self.assertEqual(value(h, n + "_bucket", le="0.02"), 2)
        self.assertEqual(value(h, n + "_bucket", le="0.05"), 3)
        self.assertEqual(value(h, n + "_bucket", le="5"), 3)  # as before: "5", "1"
        self.assertEqual(value(h, n + "_bucket", le="+Inf"), 4)
        self.assertEqual(value(h, n + "_count"), 4)
        self.assertAlmostEqual(value(h, n + "_sum"), 7.0335, places=9)
        buckets = [s for s in h.samples if s.name == n + "_bucket"]
        self.assertEqual(len(buckets), 49)  # the 48 bounds of kLatencyBounds and +Inf
        counts = [s.value for s in buckets]
        self.assertEqual(counts, sorted(counts), "buckets are cumulative")

    def test_stage_histograms_are_labelled_series_of_one_family(self):
        h = self.f["roomwise_task_request_stage_seconds"]
        self.assertEqual(h.type, "histogram")
        n = "roomwise_task_request_stage_seconds"
        self.assertEqual(value(h, n + "_bucket", stage="snapshot", le="0.0025"), 1)
        self.assertEqual(value(h, n + "_bucket", stage="claim", le="0.005"), 1)
        self.assertEqual(value(h, n + "_bucket", stage="claim", le="0.25"), 2)
        self.assertEqual(value(h, n + "_count", stage="claim"), 2)
        self.assertAlmostEqual(value(h, n + "_sum", stage="snapshot"), 0.002, places=9)


class BridgeMetrics(unittest.TestCase):
    def test_counters(self):
        f = parse("bridge")
        self.assertEqual(value(f["roomwise_vda5050_messages_accepted"],
                               "roomwise_vda5050_messages_accepted_total", topic="state"), 2)
        self.assertEqual(value(f["roomwise_vda5050_messages_rejected"],
                               "roomwise_vda5050_messages_rejected_total", topic="state",
                               reason="not_json"), 1)
        self.assertEqual(value(f["roomwise_vda5050_publish_refused"],
                               "roomwise_vda5050_publish_refused_total", topic="order"), 1)
        sensor = f["roomwise_vda5050_door_sensor_readings"]
        self.assertEqual(value(sensor, "roomwise_vda5050_door_sensor_readings_total",
                               outcome="measured"), 1)
        self.assertEqual(value(sensor, "roomwise_vda5050_door_sensor_readings_total",
                               outcome="repeated"), 2)
        for fam in f.values():
            self.assertEqual(fam.type, "counter", fam.name)


if __name__ == "__main__":
    unittest.main()
