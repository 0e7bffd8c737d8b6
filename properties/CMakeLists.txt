# (populated by its issue)
