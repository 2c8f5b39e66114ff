package org.pddls.cli;

/**
 * An {@link Error} of the JVM (out of memory, stack overflow) that ended a command, carried to the error
 * handler as an exception so that it prints one line and exits 1, like any internal error, with the stack
 * trace only on request.
 */
final class JvmFailure extends RuntimeException {

  private JvmFailure(String message, VirtualMachineError cause) {
    super(message, cause);
  }

  static JvmFailure of(VirtualMachineError e) {
    if (e instanceof OutOfMemoryError) {
      return new JvmFailure("out of memory (raise -Xmx: java -Xmx4g -jar ..., or"
          + " PDDLS_JAVA_OPTS=-Xmx4g with the launcher; or use --max-input-size, --max-rule-results or"
          + " --max-states to bound the work)", e);
    }
    if (e instanceof StackOverflowError) {
      return new JvmFailure("stack overflow: the input is nested too deeply (simplify it, or raise the"
          + " stack size: java -Xss64m -jar ..., or PDDLS_JAVA_OPTS=-Xss64m with the launcher)", e);
    }
    return new JvmFailure("the Java virtual machine failed: " + e, e);
  }
}
