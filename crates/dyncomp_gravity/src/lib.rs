//! Point-mass, spherical-harmonic and third-body gravity; gravity-gradient matrix; ICGEM .gfc reader.
