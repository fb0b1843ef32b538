"""The fault campaign: hard kills, a full disk, damaged results and hostile meshes, measured.

``python -m pipeline.faults`` runs it on the smoke profile and prints one table (fault,
trials, survived, data lost); ``--short`` is CI's form.
"""
