"""The FMU side: the one interface declaration, the co-simulation contract, and fmpy-side helpers.

:mod:`.interface` declares every FMU variable once (it generates the
modelDescription.xml, the tables of docs/interface.md and the C header), :mod:`.cosim` is
the contract both FMUs implement (parameters, input conditioning, the slip
lag, one step), and :mod:`.fmpy_tire` drives a built FMU from a master loop.
"""
