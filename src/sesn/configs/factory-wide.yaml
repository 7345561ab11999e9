# factory-range.yaml with a wider scan encoder (docs/learning.md, What was tried 17): each scan
# branch is one linear layer, and with 32 features the static branch compresses 90 pooled
# sectors (nearest and farthest returns) of every layout kind into 32 units. 128 features per
# branch cost 1.6x the learner time (sesn bench learner: 87 against 140 updates/s at batch 256).
extends: factory-range
td3:
  network:
    scan_features: 128             # departure: 128 static and 128 dynamic scan features (fast.yaml: 32)
