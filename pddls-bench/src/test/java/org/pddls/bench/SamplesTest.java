package org.pddls.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Nearest-rank percentiles and the median of unsorted samples. */
class SamplesTest {

  private static final Samples TWENTY = new Samples(
      new double[] {20, 1, 19, 2, 18, 3, 17, 4, 16, 5, 15, 6, 14, 7, 13, 8, 12, 9, 11, 10});

  @ParameterizedTest
  @CsvSource({"50, 10", "95, 19", "100, 20", "5, 1", "1, 1"})
  void percentileIsTheNearestRank(double p, double expected) {
    assertEquals(expected, TWENTY.percentile(p));
  }

  @ParameterizedTest
  @CsvSource({"0", "101", "-1"})
  void percentileOutsideTheRangeIsRefused(double p) {
    assertThrows(IllegalArgumentException.class, () -> TWENTY.percentile(p));
  }

  @ParameterizedTest
  @CsvSource({"10.5"})
  void medianOfAnEvenCountIsTheMeanOfTheMiddleTwo(double expected) {
    assertEquals(expected, TWENTY.median());
  }
}
