"""The tests' own comparison of printed output (tests/reference.py) accepts what another CPU may
print and nothing else."""

from reference import key_differences, same_output


def test_same_output_tolerates_the_last_bits_only():
    assert same_output("θ = 30.0000°, r = 6.123233995736766e-17", "θ = 30.0000°, r = 0.0")
    assert same_output("[0.70710678, -0.0000]", "[0.70710679, 0.0000]")   # one unit of the last digit
    assert not same_output("[0.7071, 0.5]", "[0.7073, 0.5]")               # two units: another value
    assert not same_output("3 branches", "4 branches")                      # counts are exact
    assert not same_output("elbow up", "elbow down")
    assert not same_output("1, 2", "1, 2, 3")


def test_key_differences_reads_numbers_inside_texts():
    a = '[answers."ex-1"]\na = "[1, 4.29289321881]"\n'
    assert not key_differences(a, a.replace("4.29289321881", "4.29289321882"))
    assert key_differences(a, a.replace("4.29289321881", "4.2929"))
