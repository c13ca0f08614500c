# One wrft evaluation as a Kubernetes Indexed Job: pod k runs shard k of N (docs/scale-out.md).
# The image holds a built wrft (the README's first command); results go to a shared volume, then
#   wrft merge /results/navtest-pdm/shard-* --out /results/navtest-pdm/merged
apiVersion: batch/v1
kind: Job
metadata:
  name: wrft-navtest-pdm
spec:
  completionMode: Indexed
  completions: 8        # N shards ...
  parallelism: 8
  backoffLimit: 4
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: wrft
          image: registry.example.org/wrft:latest   # your build of this repository
          workingDir: /wrft
          env:
            - name: WRFT_SHARD_COUNT
              value: "8"    # ... the same N as completions
          command: ["/bin/bash", "-c"]
          args:
            - >-
              ./build/wrft run --suite navtest --policy pdm-closed --shard auto --resume
              --allow-failures --out /results/navtest-pdm/shard-${JOB_COMPLETION_INDEX}
          resources:
            requests: {cpu: "1", memory: 4Gi}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: wrft-results}
