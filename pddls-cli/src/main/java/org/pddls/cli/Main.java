package org.pddls.cli;

/**
 * The jar's entry point: {@code java -jar pddls-cli.jar} runs the command in a JVM started with the
 * launcher's class cache when the launcher has made one for this jar and this Java ({@link CachedRelaunch}),
 * else here. Kept apart from {@link PddlsCommand} so that deciding loads neither picocli nor a library.
 */
public final class Main {

  private Main() {}

  public static void main(String[] args) {
    CachedRelaunch.runIfCached(args);
    PddlsCommand.main(args);
  }
}
