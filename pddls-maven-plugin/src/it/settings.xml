<?xml version="1.0" encoding="UTF-8"?>
<!-- The invoker's builds: their local repository is target/it-repo (the plugin and its dependencies, put there
     by invoker:install); anything else comes from the user's repository, read as a file repository. -->
<settings>
  <mirrors>
    <mirror>
      <id>user-repository</id>
      <mirrorOf>*</mirrorOf>
      <url>file://${user.home}/.m2/repository</url>
    </mirror>
  </mirrors>
</settings>
