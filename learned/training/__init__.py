"""Making the learned detectors' weights: rendered data sets (`data`, with the scene-independent
`appearance` and `solids` and one module per scene, `dissector_scenes` and `screwcell_scenes`) and
training and evaluation (`train`, the CLI over `config`, `batches`, `losses`, `loop`, `evaluation`
and `card`). Both render with the simulation (`uibvs_sim`); the detector plugins never import them.
How it all works: docs/learned.md.

    python -m uibvs_learned.training.data  --n 6000 --out runs/learned/train.npz     # render a data set
    python -m uibvs_learned.training.train --data runs/learned/train.npz ...         # train, evaluate, ship
"""
