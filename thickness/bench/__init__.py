"""`python -m thickness.bench`: how fast the estimators are (see `__main__`)."""
