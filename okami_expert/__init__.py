"""okami_expert: OKAMI stage 1 (reference plans from one human demo) and stage 2 (the retargeting expert)."""
