# the runtime every front-end of the session shares (the window, the web server): the session
# thread and its loop, the bounded inbox, the newest-image slot, the key table's names; no
# window-system or network code
ambient_layer(ambient_frontend)
target_link_libraries(ambient_frontend PUBLIC ambient_viewer Threads::Threads)
