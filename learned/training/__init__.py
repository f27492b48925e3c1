"""Making the learned detectors' weights: rendered data sets (`data`) and training and evaluation
(`train`). Both render with the simulation (`uibvs_sim`); the detector plugins never import them.

    python -m uibvs_learned.training.data  --n 6000 --out runs/learned/train.npz     # render a data set
    python -m uibvs_learned.training.train --data runs/learned/train.npz ...         # train, evaluate, ship
"""
