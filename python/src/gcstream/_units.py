"""Quantities in, plain numbers in gcstream's units (kpc, km/s, Msun) to the engine."""
import astropy.units as u
import numpy as np


def value_in(x, unit, name):
    """x as a float64 numpy array in `unit`: a Quantity is converted (a wrong dimension is
    a ValueError naming `name`), a plain number or array is taken to be in `unit`."""
    if isinstance(x, u.Quantity):
        try:
            x = x.to_value(unit)
        except u.UnitConversionError as e:
            raise ValueError(f"{name}: {e}") from None
    try:
        return np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{name}: expected numbers ({e})") from None


def rows3(x, unit, name):
    a = np.ascontiguousarray(value_in(x, unit, name))
    if a.ndim == 1 and a.shape[0] == 3:
        a = a.reshape(1, 3)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"{name}: expected an array of shape (N, 3), not {a.shape}")
    return a


def column(x, unit, name, n):
    a = value_in(x, unit, name)
    a = np.full(n, float(a)) if a.ndim == 0 else np.ascontiguousarray(a)
    if a.shape != (n,):
        raise ValueError(f"{name}: expected {n} values, not an array of shape {a.shape}")
    return a
