package org.pddls.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Set;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.SourceSpan;
import picocli.CommandLine.Model.ArgSpec;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;

/**
 * The files a command is given, checked before any is read: each must be a regular file (a device, a FIFO
 * or a socket could be endless, as {@code /dev/zero} is) no larger than {@code --max-input-size}. Every
 * option and parameter of type {@link Path} is an input except those that name outputs, folders or
 * programs; a missing file is left to the reader, which says so in its own words. The same bound is given
 * to the context loader ({@link ContextOptions}), which reads the files contexts reference.
 */
final class InputChecks {

  /** Path options that are not files to read. */
  private static final Set<String> NOT_INPUTS =
      Set.of("--out", "--output", "-o", "--allow-folder", "--planner-path");

  private final CommandSpec spec;
  private final long maxBytes;

  private InputChecks(CommandSpec spec, long maxBytes) {
    this.spec = spec;
    this.maxBytes = maxBytes;
  }

  static InputChecks of(CommandSpec spec, long maxBytes) {
    return new InputChecks(spec, maxBytes);
  }

  /** Checks every input file; all problems are reported together, in an {@link InputException}. */
  void checkAll() {
    applyToContexts(spec);
    List<Diagnostic> problems = new ArrayList<>();
    List<ArgSpec> args = new ArrayList<>(spec.options());
    args.addAll(spec.positionalParameters());
    for (ArgSpec arg : args) {
      if (arg instanceof OptionSpec option && List.of(option.names()).stream().anyMatch(NOT_INPUTS::contains)) {
        continue;
      }
      for (Path file : paths(arg.getValue())) {
        Diagnostic d = check(file, maxBytes);
        if (d != null) {
          problems.add(d);
        }
      }
    }
    if (!problems.isEmpty()) {
      throw new InputException(problems);
    }
  }

  /** What is wrong with reading {@code file}, or null (also null when it is missing: the reader says so). */
  static Diagnostic check(Path file, long maxBytes) {
    if (!Files.exists(file) || Files.isDirectory(file)) {
      return null;
    }
    SourceSpan where = new SourceSpan(file.toString(), 0, 0, 0, 0);
    if (!Files.isRegularFile(file)) {
      return Diagnostic.error(where, "not-a-file", "is not a regular file (a device, a FIFO or a socket)",
          "give a file; to read a stream, save it to a file first");
    }
    long size;
    try {
      size = Files.size(file);
    } catch (IOException e) {
      return null;
    }
    if (size > maxBytes) {
      return Diagnostic.error(where, "input-too-large",
          "is " + ByteSize.describe(size) + ", larger than --max-input-size (" + ByteSize.describe(maxBytes) + ")",
          "raise --max-input-size, e.g. --max-input-size " + suggestion(size));
    }
    return null;
  }

  private static String suggestion(long size) {
    long mb = (size >> 20) + 1;
    return mb < 1024 ? mb + "m" : ((size >> 30) + 1) + "g";
  }

  private static List<Path> paths(Object value) {
    List<Path> paths = new ArrayList<>();
    if (value instanceof Path p) {
      paths.add(p);
    } else if (value instanceof Collection<?> c) {
      c.stream().filter(Path.class::isInstance).map(Path.class::cast).forEach(paths::add);
    }
    return paths;
  }

  private void applyToContexts(CommandSpec command) {
    for (CommandSpec mixin : command.mixins().values()) {
      if (mixin.userObject() instanceof ContextOptions contexts) {
        contexts.maxDocumentBytes = maxBytes;
      }
      applyToContexts(mixin);
    }
  }
}
