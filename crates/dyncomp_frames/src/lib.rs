//! Earth orientation (IAU-76/80 RNP), geodetic coordinates, LVLH, Euler angles and quaternions.
