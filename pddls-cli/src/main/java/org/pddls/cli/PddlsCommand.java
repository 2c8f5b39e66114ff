package org.pddls.cli;

/** Placeholder until the CLI lands. */
public final class PddlsCommand {
  public static void main(String[] args) {}
}
