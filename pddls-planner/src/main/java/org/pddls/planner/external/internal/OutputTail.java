package org.pddls.planner.external.internal;

import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/** The end of a planner's output, which is where planners say what went wrong. */
public final class OutputTail {

  static final int MAX_BYTES = 4000;
  static final int MAX_LINES = 25;

  private OutputTail() {}

  /** The tails of both streams under headings, leaving out an empty one. */
  public static String describe(Path stdout, Path stderr) {
    StringBuilder text = new StringBuilder();
    append(text, "stderr", tail(stderr));
    append(text, "stdout", tail(stdout));
    return text.length() == 0 ? "(the planner printed nothing)" : text.toString().stripTrailing();
  }

  private static void append(StringBuilder text, String heading, String tail) {
    if (!tail.isBlank()) {
      text.append("--- ").append(heading).append(" (last lines) ---\n").append(tail.stripTrailing()).append('\n');
    }
  }

  /** The last {@link #MAX_LINES} lines within the last {@link #MAX_BYTES} bytes of a file ("" if unreadable). */
  public static String tail(Path file) {
    if (file == null || !Files.isRegularFile(file)) {
      return "";
    }
    try (RandomAccessFile in = new RandomAccessFile(file.toFile(), "r")) {
      long length = in.length();
      int size = (int) Math.min(length, MAX_BYTES);
      byte[] bytes = new byte[size];
      in.seek(length - size);
      in.readFully(bytes);
      String text = new String(bytes, StandardCharsets.UTF_8);
      String[] lines = text.split("\\R");
      int from = Math.max(0, lines.length - MAX_LINES);
      // The first line of a cut-off window is usually partial; drop it unless it is all there is.
      if (from == 0 && size < length && lines.length > 1) {
        from = 1;
      }
      return String.join("\n", java.util.Arrays.asList(lines).subList(from, lines.length));
    } catch (IOException e) {
      return "";
    }
  }

  /** The whole file as text ("" if absent); for outputs the caller knows to be small or must scan. */
  public static String read(Path file) {
    try {
      // Decoded leniently: a planner that prints odd bytes must not hide its plan or its error.
      return Files.isRegularFile(file) ? new String(Files.readAllBytes(file), StandardCharsets.UTF_8) : "";
    } catch (IOException e) {
      return "";
    }
  }
}
