package org.pddls.bench;

import java.util.Arrays;

/**
 * The measured iterations of one contender on one case: time per parse of each iteration (an iteration may
 * batch several parses of a small input), and bytes allocated per parse.
 */
public record Measurement(String contender, BenchCase input, double[] nanosPerParse, long parsesPerIteration,
    double allocatedBytesPerParse) {

  public Measurement {
    nanosPerParse = nanosPerParse.clone();
    Arrays.sort(nanosPerParse);
  }

  public double medianNanos() {
    int n = nanosPerParse.length;
    return n % 2 == 1 ? nanosPerParse[n / 2] : (nanosPerParse[n / 2 - 1] + nanosPerParse[n / 2]) / 2;
  }

  public double minNanos() {
    return nanosPerParse[0];
  }

  public double maxNanos() {
    return nanosPerParse[nanosPerParse.length - 1];
  }

  /** Half the range between the fastest and the slowest iteration, relative to the median. */
  public double spread() {
    return (maxNanos() - minNanos()) / 2 / medianNanos();
  }

  /** Input megabytes (10^6 bytes, domain and problem) per second at the median. */
  public double megabytesPerSecond() {
    return input.totalBytes() / 1e6 / (medianNanos() / 1e9);
  }

  /** Init atoms per second at the median. */
  public double atomsPerSecond() {
    return input.initAtoms() / (medianNanos() / 1e9);
  }

  /** Milliseconds per input megabyte at the median: constant if parse time is linear in size. */
  public double millisPerMegabyte() {
    return medianNanos() / 1e6 / (input.totalBytes() / 1e6);
  }
}
