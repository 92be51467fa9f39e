# What a peer leaves in shared memory, as any words: an envelope, a ring with its slots,
# a whole block with its directory, rings and topics.
mitpar_add_fuzz_target(envelope_fuzz SOURCES envelope_fuzz.cpp LIBS mitpar_messaging)
mitpar_add_fuzz_target(ring_fuzz SOURCES ring_fuzz.cpp LIBS mitpar_messaging)
mitpar_add_fuzz_target(shared_block_fuzz SOURCES shared_block_fuzz.cpp LIBS mitpar_messaging)
