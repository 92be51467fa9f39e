mitpar_add_gtest(hal_messaging_test
  SOURCES
    crc32_test.cpp
    envelope_test.cpp
    ring_test.cpp
    ring_interleaving_test.cpp
    corruption_test.cpp
    topic_test.cpp
    shared_block_test.cpp
    channel_test.cpp
  LIBS mitpar_messaging)

mitpar_add_benchmark(messaging_ring_bench SOURCES messaging_ring_bench.cpp LIBS mitpar_messaging)
