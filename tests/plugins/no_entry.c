/* A shared library that is not a battswarm plugin: it exports no battswarm_plugin. */
int not_a_plugin(void) { return 42; }
