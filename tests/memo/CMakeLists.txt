# Reproduction of the memo's numbers (JSC-16238), from the oracle and from the variants'
# own accept decisions.
dpcheck_add_test(test_memo SOURCES test_memo_equations.cpp test_memo_lambda.cpp
                 LIBS dpcheck::oracle dpcheck::properties LABELS memo)
