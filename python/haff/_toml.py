"""Python values as TOML text, for haff.Config(dict) and Config.set(): the configuration is then
loaded by the same C++ loader as a TOML file given to `haff run`."""
import math
import numbers

__all__ = ["value_text", "document"]


def _key(k):
    k = str(k)
    if k and all(c.isalnum() or c in "_-" for c in k):
        return k
    return '"' + k.replace("\\", "\\\\").replace('"', '\\"') + '"'


def value_text(v, where="value"):
    """One value (bool, int, float, str, or a list of these) in TOML syntax."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        x = float(v)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        text = repr(x)
        return text if any(c in text for c in ".en") else text + ".0"
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if hasattr(v, "tolist"):  # numpy scalars and arrays
        return value_text(v.tolist(), where)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(value_text(x, where) for x in v) + "]"
    raise TypeError(f"{where}: {type(v).__name__} cannot be written as a TOML value "
                    "(use bool, int, float, str, or a list of them)")


def document(tables):
    """A TOML document from a dict of tables (nested dicts; top-level scalars are allowed too)."""
    lines = []

    def emit(table, prefix):
        subtables = []
        for k, v in table.items():
            if isinstance(v, dict):
                subtables.append((k, v))
            else:
                lines.append(f"{_key(k)} = {value_text(v, prefix + str(k))}")
        for k, v in subtables:
            name = prefix + _key(k)
            lines.append(f"\n[{name}]")
            emit(v, name + ".")

    if not isinstance(tables, dict):
        raise TypeError(f"a configuration is a dict of tables, not {type(tables).__name__}")
    emit(tables, "")
    return "\n".join(lines) + "\n"
