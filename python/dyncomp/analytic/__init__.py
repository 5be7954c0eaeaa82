"""Analytic references: each usable as a federate of its own or as a check on one log."""
