package org.pddls.bench;

/** What one contender gave on one case: a measurement, or why it has none (rejected input, not implemented). */
public record Outcome(String contender, BenchCase input, Measurement measurement, String failure) {

  static Outcome measured(Measurement m) {
    return new Outcome(m.contender(), m.input(), m, null);
  }

  static Outcome failed(String contender, BenchCase input, String why) {
    return new Outcome(contender, input, null, why);
  }

  boolean ok() {
    return measurement != null;
  }
}
