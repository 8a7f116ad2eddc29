"""The road's PSD in both forms (paper filter, ISO 8608 line) and the road's table."""
from halfcar.case import frequency_grid
from halfcar.glue.io import write_csv
from halfcar.glue.job import job
from halfcar.params import load_road
from halfcar.tables import road_psd_table, road_table


def main(sm, log):
    p = sm.params
    road = load_road(sm.input.road)
    write_csv(sm.output.psd, road_psd_table(road, p.speed, frequency_grid(p.band_hz, p.n_freq)))
    write_csv(sm.output.table, road_table(road, p.speed))
    log.info("%s", road.origin)


job(snakemake, main)  # noqa: F821
