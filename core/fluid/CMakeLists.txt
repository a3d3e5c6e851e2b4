# module fluid
