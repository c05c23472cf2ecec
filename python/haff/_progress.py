"""Progress of a run in Python: a tqdm bar (progress=True), a callable, or nothing."""

__all__ = ["reporter"]


class _Bar:
    """A tqdm bar over the fraction of the ensemble done, in per cent: tqdm.auto's, which is a
    widget in Jupyter and text on stderr elsewhere."""

    def __init__(self, realisations):
        from tqdm.auto import tqdm
        self.realisations = realisations
        self.bar = tqdm(total=100.0, unit="%", desc=f"haff run ({realisations} realisations)",
                        bar_format="{desc}: {percentage:3.0f}%|{bar}| [{elapsed}<{remaining}{postfix}]")

    def __call__(self, p):
        self.bar.n = round(100.0 * p["fraction"], 1)
        running = p["running"]
        where = ""
        if running:
            r = running[0]
            where = f"{r['phase']} #{r['realisation']} tau {r['tau']:.4g} T {r['temperature']:.4g}, "
        self.bar.set_postfix_str(f"{where}{p['finished']}/{p['realisations']} done, "
                                 f"{p['collisions_per_s']:.3g} coll/s", refresh=False)
        self.bar.refresh()

    def close(self, finished):
        if finished:
            self.bar.n = 100.0
            self.bar.set_postfix_str(f"{self.realisations}/{self.realisations} done", refresh=False)
        self.bar.close()


class _Nothing:
    def close(self, finished):
        pass


class _Callback:
    def __init__(self, f):
        self.f = f

    def __call__(self, p):
        self.f(p)

    def close(self, finished):
        pass


def reporter(progress, realisations):
    """The object that receives progress reports: None when no reports are wanted."""
    if progress is None or progress is False:
        return _Nothing()
    if progress is True:
        return _Bar(realisations)
    if callable(progress):
        return _Callback(progress)
    raise TypeError("progress must be True (a tqdm bar), False/None, or a callable taking one dict")
