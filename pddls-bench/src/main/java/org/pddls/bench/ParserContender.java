package org.pddls.bench;

/** One parser under test: parses a case's domain and problem, and says how many init elements it saw. */
public interface ParserContender {

  /** Short name for the table. */
  String name();

  /**
   * Parses the domain and the problem of {@code c}; returns what the parser built (kept alive by the harness
   * until the timing is taken, so the work cannot be optimised away). Throws when the input is rejected.
   */
  Object parse(BenchCase c) throws Exception;

  /** Init elements in a result of {@link #parse}, to check that the parser read the whole problem. */
  long initAtoms(Object result);
}
