robot: alphred2
mode: crawl
