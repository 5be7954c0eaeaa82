//! MET V2.0 (Marshall Engineering Thermosphere) atmosphere.
