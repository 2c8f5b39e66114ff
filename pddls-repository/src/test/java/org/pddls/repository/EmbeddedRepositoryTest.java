package org.pddls.repository;

/** The repository suite on an embedded TDB2 dataset in a folder. */
class EmbeddedRepositoryTest extends RepositoryContract {

  @Override
  SkillRepository newRepository() {
    return SkillRepository.open(work.resolve("repo"));
  }

  /** A second repository object on the folder: the process's one dataset, reached as a new client would. */
  @Override
  SkillRepository anotherClient() {
    return SkillRepository.open(work.resolve("repo"));
  }
}
