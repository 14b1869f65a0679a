"""V2X runtime: messages on a wire between agent processes (codec, authentication, emulated links, ego loop).

A layer on top of :mod:`bm2cp.models`: it calls the same model parts ``bm2cp eval`` uses and the models never
import it.
"""
