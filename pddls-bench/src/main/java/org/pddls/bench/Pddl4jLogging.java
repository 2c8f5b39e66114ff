package org.pddls.bench;

/**
 * Silences the log4j 2.11.0 that the PDDL4J jar bundles, before its first logger exists: our own
 * configuration (root level off, no appenders) replaces the jar's log4j2.xml, which logs the parser at trace
 * level to the console. Lookups are disabled as well (CVE-2021-44228): the benchmark only feeds it known
 * files, but the flag costs nothing.
 */
final class Pddl4jLogging {

  private static final String CONFIG = "org/pddls/bench/pddl4j-log4j2-off.xml";

  private Pddl4jLogging() {}

  static void silence() {
    System.setProperty("log4j.configurationFile", CONFIG);
    System.setProperty("log4j2.formatMsgNoLookups", "true");
    System.setProperty("log4j2.disable.jmx", "true");
  }
}
