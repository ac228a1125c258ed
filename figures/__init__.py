"""Figures 1-18, Table I, the paper-vs-ours report and the movies.

One module per paper item, each with make(inputs, tables, output); shared look in
`figures.style`, shared reading in `figures._common`, drawing blocks in `figures._draw`.
"""
