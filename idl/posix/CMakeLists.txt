# pmesh_posix: the one POSIX I/O layer (owned descriptors, non-blocking reads and writes with one
# result type, TCP, pseudo-terminals). No DDS: cores may use it.
add_library(pmesh_posix STATIC fd_io.cc pseudo_terminal.cc tcp_socket.cc unique_fd.cc)
pmesh_export_headers(pmesh_posix CORE)
