# filled by the io library
