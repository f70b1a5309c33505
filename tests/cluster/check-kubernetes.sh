#!/usr/bin/env bash
# Checks examples/kubernetes/render-job.yaml, which cannot run here (no cluster):
#   1. against the Kubernetes OpenAPI schema, strictly (unknown fields refused), with
#      kubernetes-validate (PyPI; it ships the schemas, so no network is needed to check);
#   2. structurally: an Indexed Job whose pods run `splinefig batch --shard
#      $((JOB_COMPLETION_INDEX+1))/$N` with N equal to spec.completions, one manifest per
#      shard, --skip-up-to-date for retried pods, input and output on one shared volume.
#   tests/cluster/check-kubernetes.sh [PYTHON]   (a Python with kubernetes-validate and PyYAML)
# Under CI a missing validator fails the check; elsewhere it is skipped.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
PY=${1:-python3}
JOB="$ROOT/examples/kubernetes/render-job.yaml"
if ! "$PY" -c 'import kubernetes_validate, yaml' 2>/dev/null; then
  if [ -n "${CI:-}" ]; then
    echo "kubernetes check: FAILED: $PY has no kubernetes_validate (pip install kubernetes-validate)" >&2
    exit 1
  fi
  echo "kubernetes check: skipped: $PY has no kubernetes_validate (pip install kubernetes-validate)" >&2
  exit 0
fi
"$PY" -m kubernetes_validate --strict --quiet "$JOB" \
  || { echo "kubernetes check: FAILED: $JOB does not match the Kubernetes schema" >&2; exit 1; }
"$PY" - "$JOB" <<'PYEOF' || { echo "kubernetes check: FAILED: structure" >&2; exit 1; }
import sys, yaml
job = yaml.safe_load(open(sys.argv[1]))
assert job["apiVersion"] == "batch/v1" and job["kind"] == "Job"
spec = job["spec"]
assert spec["completionMode"] == "Indexed"
pod = spec["template"]["spec"]
assert pod["restartPolicy"] == "Never"
(c,) = pod["containers"]
script = " ".join(c["command"] + c["args"])
env = {e["name"]: e["value"] for e in c["env"]}
assert int(env["N"]) == spec["completions"], "N must equal spec.completions"
for part in ["splinefig batch", "--shard $((JOB_COMPLETION_INDEX+1))/$N",
             "--manifest /work/out/manifest-$((JOB_COMPLETION_INDEX+1)).json",
             "--skip-up-to-date", "--out-dir /work/out", "/work/data"]:
    assert part in script, part
(mount,) = c["volumeMounts"]
(vol,) = pod["volumes"]
assert mount["name"] == vol["name"] and mount["mountPath"] == "/work"
assert "persistentVolumeClaim" in vol
PYEOF
# The schema check must be able to fail: a misspelt field is refused.
sed 's/completionMode: Indexed/completionMod: Indexed/' "$JOB" >"${TMPDIR:-/tmp}/bad-job.$$.yaml"
if "$PY" -m kubernetes_validate --strict --quiet "${TMPDIR:-/tmp}/bad-job.$$.yaml" >/dev/null 2>&1; then
  rm -f "${TMPDIR:-/tmp}/bad-job.$$.yaml"
  echo "kubernetes check: FAILED: the validator accepted a misspelt field" >&2
  exit 1
fi
rm -f "${TMPDIR:-/tmp}/bad-job.$$.yaml"
echo "kubernetes check: passed (schema and structure; not run on a cluster)" >&2
