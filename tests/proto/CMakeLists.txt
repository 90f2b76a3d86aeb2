shepherd_test(proto_json_test SOURCES json_test.cc LIBS shepherd_json)
