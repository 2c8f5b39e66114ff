package org.pddls.bench;

/**
 * The measured iterations of one contender on one case: time per parse of each iteration (an iteration may
 * batch several parses of a small input), and bytes allocated per parse.
 */
public record Measurement(String contender, BenchCase input, Samples samples, long parsesPerIteration,
    double allocatedBytesPerParse) {

  public Measurement(String contender, BenchCase input, double[] nanosPerParse, long parsesPerIteration,
      double allocatedBytesPerParse) {
    this(contender, input, new Samples(nanosPerParse), parsesPerIteration, allocatedBytesPerParse);
  }

  public double medianNanos() {
    return samples.median();
  }

  public double minNanos() {
    return samples.min();
  }

  public double maxNanos() {
    return samples.max();
  }

  /** Half the range between the fastest and the slowest iteration, relative to the median. */
  public double spread() {
    return samples.spread();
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
