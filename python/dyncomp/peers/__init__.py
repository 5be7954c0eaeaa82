"""Other teams' simulators run by dyncomp as federates of the catalogue (Orekit, Basilisk, GMAT).

Each adapter lives in its own module, is an optional extra, and runs its tool in a separate
process. :mod:`dyncomp.peers.base` defines the interface every adapter implements.
"""
