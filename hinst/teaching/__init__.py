"""One-shot teaching from a 2-D camera (SPEC 7; paper: Visual Guidance and Self-Adaptation, Fig. 5).

- ``tracking``: MediaPipe Hands -> 21 landmarks, EPnP hand pose, the per-frame pipeline and CSV.
- ``intent``: finger flexion, fuzzy posture classes (relaxed / picking / forceful), smoothing.
- ``demos``: synthetic demonstrations rendered through a pinhole camera, and their recovery.
"""
