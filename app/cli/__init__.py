"""The command line (`python -m app …`, `datorgrafik …`): one module per subcommand."""
