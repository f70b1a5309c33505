# Render a folder of point files on Kubernetes: an Indexed Job of N completions, where pod
# JOB_COMPLETION_INDEX (0..N-1) renders shard JOB_COMPLETION_INDEX+1 of N and writes its own
# manifest. Input and output live on one shared volume (a ReadWriteMany claim).
#
#   kubectl apply -f examples/kubernetes/render-job.yaml
#   kubectl wait --for=condition=complete job/splinefig-render --timeout=1h
#   splinefig merge-manifests /work/out/manifest-*.json --inputs /work/data --recursive \
#     -o /work/out/manifest.json
#
# Keep N (env below) equal to spec.completions. A pod that is retried resumes with
# --skip-up-to-date: the figures its earlier try finished are not rendered again.
# Checked against the Kubernetes schema (tests/cluster/check-kubernetes.sh); not run on a
# cluster.
apiVersion: batch/v1
kind: Job
metadata:
  name: splinefig-render
  labels:
    app.kubernetes.io/name: splinefig
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 8
  template:
    metadata:
      labels:
        app.kubernetes.io/name: splinefig
    spec:
      restartPolicy: Never
      containers:
        - name: render
          # Any image with the splinefig binary on PATH (cargo install --path . in a
          # Dockerfile, or the binary copied into a debian:bookworm-slim image).
          image: registry.example.com/splinefig:0.1.0
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec splinefig batch /work/data --recursive --out-dir /work/out
              --shard $((JOB_COMPLETION_INDEX+1))/$N
              --manifest /work/out/manifest-$((JOB_COMPLETION_INDEX+1)).json
              --skip-up-to-date -j 2
          env:
            - name: N
              value: "4"
          resources:
            requests:
              cpu: "2"
              memory: 256Mi
            limits:
              memory: 512Mi
          volumeMounts:
            - name: work
              mountPath: /work
      volumes:
        - name: work
          persistentVolumeClaim:
            claimName: splinefig-work
