# An image's ELF symbol table, for host tools that find the image's functions by name.
mitpar_host_library(mitpar_elf symbol_table.cpp)
