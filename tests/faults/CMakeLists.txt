# Fault injection across the system (issue 8, docs/reliability.md): full disks and unwritable
# paths for every writer, and the live loop under hostile clients, stalls, bursts and blow-ups.
kw_add_test(faults_test DEPS kw_live kw_optimize)
