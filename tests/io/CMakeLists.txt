kinema_test(kinema_file_test SOURCES kinema_file_test.cpp LIBS kinema_io)
kinema_test(atomic_file_test SOURCES atomic_file_test.cpp LIBS kinema_io)
