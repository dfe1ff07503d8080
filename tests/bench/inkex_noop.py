#!/usr/bin/env python3
"""A no-op inkex effect: parses the document and writes it back unchanged (the benchmark's peer).

Run as: PYTHONPATH=/usr/share/inkscape/extensions /usr/bin/python3 inkex_noop.py FILE > out.svg
"""
import inkex


class NoOp(inkex.EffectExtension):
    """Does nothing to the document; inkex still loads it and writes it to stdout."""

    def effect(self):
        pass

    def has_changed(self, ret):
        # inkex writes nothing when the document is unchanged; the peer writes it back.
        return True


if __name__ == "__main__":
    NoOp().run()
