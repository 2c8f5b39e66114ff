package org.pddls.core.diag;

/** The root of every exception the PDDLS library throws on purpose. */
public class PddlsException extends RuntimeException {

  public PddlsException(String message) {
    super(message);
  }

  public PddlsException(String message, Throwable cause) {
    super(message, cause);
  }
}
