add_subdirectory(harris-ref)
