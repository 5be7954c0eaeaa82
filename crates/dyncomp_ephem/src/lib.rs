//! DE405 Chebyshev ephemeris evaluation (Sun and Moon, geocentric).
