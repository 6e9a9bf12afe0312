# the server tests talk through the raw-socket client of src/net/raw_ws_client.h
kw_add_test(net_test DEPS kw_net)
