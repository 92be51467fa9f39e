# The engine: the cage (device models on one ModelBus per CPU, the boards' driver sets
# (board/cage) on them, the plant wired in), the lockstep scheduler with its watchdog, fault injection.
# The driver libraries are linked only (LINK_ONLY): their firmware compile rules (no
# exceptions) are not this host code's; their headers compile here with host rules.
mitpar_host_library(mitpar_engine
  ram_model.cpp
  doorbell_gate.cpp
  jr3_words.cpp
  interrupt_acknowledge.cpp
  cage_model.cpp
  trace.cpp
  faults.cpp
  scheduler.cpp)
target_link_libraries(mitpar_engine PUBLIC mitpar_devices mitpar_plant)
foreach(firmware_lib mitpar_iv3201a_drivers mitpar_dt1401_drivers mitpar_dt1406_drivers
        mitpar_mvme340_drivers mitpar_whedco_encoder_drivers mitpar_iv3273_drivers mitpar_hal)
  target_link_libraries(mitpar_engine PUBLIC $<LINK_ONLY:${firmware_lib}>)
endforeach()
