package org.pddls.bench;

import java.util.Arrays;

/** Timed durations (nanoseconds) of repeated runs, sorted: median, percentiles, range (also used for ratios). */
public record Samples(double[] nanos) {

  public Samples {
    if (nanos.length == 0) {
      throw new IllegalArgumentException("no samples");
    }
    nanos = nanos.clone();
    Arrays.sort(nanos);
  }

  public int count() {
    return nanos.length;
  }

  public double median() {
    int n = nanos.length;
    return n % 2 == 1 ? nanos[n / 2] : (nanos[n / 2 - 1] + nanos[n / 2]) / 2;
  }

  /**
   * The nearest-rank percentile ({@code p} in (0, 100]): the smallest sample that at least {@code p} % of the
   * samples do not exceed. With few samples the high percentiles are the maximum.
   */
  public double percentile(double p) {
    if (!(p > 0 && p <= 100)) {
      throw new IllegalArgumentException("percentile out of (0, 100]: " + p);
    }
    int rank = (int) Math.ceil(p / 100 * nanos.length);
    return nanos[Math.max(0, rank - 1)];
  }

  public double min() {
    return nanos[0];
  }

  public double max() {
    return nanos[nanos.length - 1];
  }

  /** Half the range between the fastest and the slowest run, relative to the median. */
  public double spread() {
    return (max() - min()) / 2 / median();
  }
}
