# A fleet's day on Kubernetes: an Indexed Job, one pod per drive (its index is the drive's,
# in name order), the recordings and the outputs on volumes (a PersistentVolumeClaim here; an
# object store mounted by its CSI driver works the same). Set `completions` to the number of
# drives. The second Job, started once the first has completed (`kubectl wait
# --for=condition=complete job/lidarfuse-day`), writes the day's summary and merges the day's
# clouds of one site (docs/fleet/finish-day.sh, in the image beside process-drive.sh).
apiVersion: batch/v1
kind: Job
metadata:
  name: lidarfuse-day
spec:
  completionMode: Indexed
  completions: 100
  parallelism: 10
  backoffLimit: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: process
          image: registry.example/lidarfuse:0.1.0
          command: ["/opt/lidarfuse/process-drive.sh"]
          args: ["$(JOB_COMPLETION_INDEX)"]
          env:
            - name: RECORDINGS
              value: /recordings
            - name: OUT
              value: /out
            - name: THREADS
              value: "2"
          resources:
            requests: { cpu: "2", memory: 2Gi }
            limits: { memory: 2Gi }
          volumeMounts:
            - { name: recordings, mountPath: /recordings, readOnly: true }
            - { name: out, mountPath: /out }
      volumes:
        - name: recordings
          persistentVolumeClaim: { claimName: recordings }
        - name: out
          persistentVolumeClaim: { claimName: lidarfuse-out }
---
apiVersion: batch/v1
kind: Job
metadata:
  name: lidarfuse-day-summary
spec:
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: summary
          image: registry.example/lidarfuse:0.1.0
          command: ["/opt/lidarfuse/finish-day.sh"]
          env:
            - name: OUT
              value: /out
            - name: SITE
              value: /out/site/site.copc.laz
          volumeMounts:
            - { name: out, mountPath: /out }
      volumes:
        - name: out
          persistentVolumeClaim: { claimName: lidarfuse-out }
