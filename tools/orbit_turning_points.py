"""Pericentres and apocentres of an orbit's r(t), shared by plot_diagnostics.py and
plot_time_series.py (they import it from their own folder)."""
import numpy as np


def turning_points(r, prominence=0.05):
    """Indices of the pericentres and apocentres of r(t): the extremes of a zigzag that
    counts a turn only once r has moved back by `prominence` of its whole range, so the
    jitter of a dissolving GC's centre near an apocentre is no pericentre."""
    r = np.asarray(r, float)
    ok = np.isfinite(r)
    if ok.sum() < 3:
        return np.array([], int), np.array([], int)
    h = prominence * (r[ok].max() - r[ok].min())
    peri, apo = [], []
    trend, ext = 0, int(np.argmax(ok))
    start = ext
    for i in range(start + 1, r.size):
        if not ok[i]:
            continue
        if trend == 0:
            if abs(r[i] - r[start]) > h:
                trend, ext = (1 if r[i] > r[start] else -1), i
        elif trend > 0:
            if r[i] >= r[ext]:
                ext = i
            elif r[ext] - r[i] > h:
                apo.append(ext)
                trend, ext = -1, i
        else:
            if r[i] <= r[ext]:
                ext = i
            elif r[i] - r[ext] > h:
                peri.append(ext)
                trend, ext = 1, i
    return np.array(peri, int), np.array(apo, int)
