# The flight geometry (issue 10): the nine elements and the chain against the oracle's
# own chain, the chain's properties, the trackers.
dpcheck_add_test(test_geometry SOURCES test_nine_elements.cpp test_chain.cpp
                 LIBS dpcheck::geometry dpcheck::properties LABELS geometry)
