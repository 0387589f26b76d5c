"""Programs from anywhere: the shipped scenes by name, scene files by path (`catalog`)."""
