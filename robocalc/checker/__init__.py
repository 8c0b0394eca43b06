"""Exercise checker: answer kinds, comparisons, feedback, answer files, grading, the bank."""
